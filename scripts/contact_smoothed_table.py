"""CONTACT's published first touch on its smoothed test-bank cases against switchsurf's, smoothed and not.

Run from the repository root, with CONTACT's measured profiles beside it in
``../shared/data/contact/measured`` (as CI lays them out):

    python scripts/contact_smoothed_table.py

Each case's input and CONTACT's reference number, with the lines of
``testbank.inp`` and ``testbank.ref_out`` they come from, are in
``tests/test_contact_smoothed.py`` (which holds the same numbers as tests).
Printed: ours − CONTACT's in µm, by ``first_touch`` and by the brute force.
"""

import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))

from switchsurf.contact import first_touch  # noqa: E402
from switchsurf.contact.brute import first_touch_brute  # noqa: E402
from test_contact_smoothed import CASES, contact_first_touch, setup  # noqa: E402

SHARED = ROOT.parent / "shared"

print("case  smoothed: first_touch  brute    |  not smoothed: first_touch  brute   (µm, ours − CONTACT)")
for k in CASES:
    row = []
    for smooth in (True, False):
        surf, wheel, y, kw, _ = setup(SHARED, k, smooth=smooth)
        ref = contact_first_touch(k)
        row += [(first_touch(surf, wheel, 0.5, y, **kw).dz - ref) * 1e6,
                (first_touch_brute(surf, wheel, 0.5, y, tol=1e-8, **kw).dz - ref) * 1e6]
    print(f"{k:4d}  {row[0]:+20.2f} {row[1]:+8.2f}    |  {row[2]:+25.2f} {row[3]:+8.2f}")
