"""Run every benchmark in this folder: ``make bench`` or ``python benchmarks/run_all.py``.

Each ``bench_*.py`` prints its own ratios against baselines measured in the
same process; this script only runs them one after another.
"""

import pathlib
import runpy
import sys

here = pathlib.Path(__file__).resolve().parent
failed = []
for script in sorted(here.glob("bench_*.py")):
    print(f"\n=== {script.name}", flush=True)
    sys.argv = [str(script)]
    try:
        runpy.run_path(str(script), run_name="__main__")
    except SystemExit as stop:            # a script that ends with sys.exit(main()) must not end the others
        if stop.code not in (None, 0):
            failed.append(script.name)
sys.exit(f"failed: {', '.join(failed)}" if failed else 0)
