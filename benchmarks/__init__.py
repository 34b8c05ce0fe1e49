"""Speed benchmarks of hjbrl: the straightforward baseline (:mod:`benchmarks.baseline`) and
the throughput table (:mod:`benchmarks.bench`, ``python -m benchmarks.bench``)."""
