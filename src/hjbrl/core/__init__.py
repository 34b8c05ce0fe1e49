"""The science: pure, batched numpy. Imports nothing else of hjbrl."""
