"""``python -m hjbrl``: the same as the ``hjbrl`` command."""

from hjbrl.cli import main

if __name__ == "__main__":
    main()
