"""``hjbrl bench``: the speed benchmark of the source checkout (``benchmarks/bench.py``).

The benchmark and its straightforward baseline live beside the package, not in it; this
module finds them when hjbrl runs from a checkout (an editable install) and says so
otherwise.
"""

from __future__ import annotations

import importlib
import sys
from pathlib import Path


def _bench_module():
    try:
        return importlib.import_module("benchmarks.bench")
    except ImportError:
        root = Path(__file__).resolve().parents[2]  # src/hjbrl/bench.py -> the checkout
        if not (root / "benchmarks" / "bench.py").is_file():
            raise ImportError("the benchmarks are in the hjbrl source checkout "
                              "(benchmarks/bench.py): run from a clone, with "
                              "pip install -e '.[fast]'") from None
        sys.path.insert(0, str(root))
        return importlib.import_module("benchmarks.bench")


def main(task: str | None = None, method: str | None = None) -> str:
    """Run the speed benchmark and return its table.

    ``task``: pendulum or cartpole (default both); ``method``: vg-exact, vg-learned,
    actor-critic or value-gradient (default all). Raises ValueError on an unknown task or
    method and ImportError if the benchmarks or numba are missing.
    """
    return _bench_module().run(task, method)


def paper() -> str:
    """Time the whole paper with 1 and 2 workers (target 3 of the speed benchmark)."""
    return _bench_module().paper()
