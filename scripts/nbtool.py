"""Keep the course notebooks in their stored form.

    python scripts/nbtool.py refresh notebooks/01-rotations.ipynb [...]
    python scripts/nbtool.py strip   notebooks/*.ipynb
    python scripts/nbtool.py check   notebooks/*.ipynb

``refresh`` runs each notebook top to bottom in a fresh kernel and stores the
outputs of the ``# NBVAL_CHECK_OUTPUT`` cells only (the numbers nbval then
compares); ``strip`` removes every other output and execution count;
``check`` fails when a notebook holds outputs nbval does not check, or edits
``sys.path``.
"""

from __future__ import annotations

import sys

import nbformat

MARK = "# NBVAL_CHECK_OUTPUT"


def is_checked(cell):
    return cell.cell_type == "code" and cell.source.lstrip().startswith(MARK)


def strip(nb):
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        if not is_checked(cell):
            cell.outputs = []
            cell.execution_count = None
        # nbval treats a cell without an execution count as unrun, so
        # checked cells keep theirs.
        cell.metadata.pop("execution", None)
    nb.metadata.pop("widgets", None)
    return nb


def refresh(path):
    from nbclient import NotebookClient

    nb = nbformat.read(path, as_version=4)
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(__import__("pathlib").Path(path).parent)}}).execute()
    nbformat.write(strip(nb), path)


def check(path):
    nb = nbformat.read(path, as_version=4)
    problems = []
    for i, cell in enumerate(nb.cells):
        if cell.cell_type == "code" and cell.outputs and not is_checked(cell):
            problems.append(f"{path}: cell {i} has stored outputs but is not a {MARK} cell")
        if cell.cell_type == "code" and "sys.path" in cell.source:
            problems.append(f"{path}: cell {i} edits sys.path")
    return problems


def main(argv):
    cmd, paths = argv[0], argv[1:]
    problems = []
    for p in paths:
        if cmd == "refresh":
            refresh(p)
            print(f"refreshed {p}")
        elif cmd == "strip":
            nbformat.write(strip(nbformat.read(p, as_version=4)), p)
        elif cmd == "check":
            problems += check(p)
        else:
            raise SystemExit(__doc__)
    print("\n".join(problems))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
