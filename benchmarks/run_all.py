"""Run every benchmark in this folder: ``make bench`` or ``python benchmarks/run_all.py``.

Each ``bench_*.py`` prints its own ratios against baselines measured in the
same process; this script only runs them one after another.
"""

import pathlib
import runpy
import sys

here = pathlib.Path(__file__).resolve().parent
for script in sorted(here.glob("bench_*.py")):
    print(f"\n=== {script.name}")
    sys.argv = [str(script)]
    runpy.run_path(str(script), run_name="__main__")
