#!/bin/sh
# Writes this folder's scenes with Open Babel's POV-Ray writer (Debian: openbabel), as a user would.
# They include babel_povray3.inc, which Debian's openbabel installs into POV-Ray's include folder.
# --gen3d places the atoms; the files are kept as written, so rerunning may move atoms slightly.
set -e
cd "$(dirname "$0")"
obabel -:"CN1C=NC2=C1C(=O)N(C(=O)N2C)C caffeine" --gen3d -O caffeine_ball_and_stick.pov
obabel -:"c1ccccc1 benzene" --gen3d -O benzene_space_fill_checker_mirror.pov -xm SPF -xc -xf
obabel -:"CC(=O)O acetic acid" --gen3d -O acetic_acid_capped_sticks_sky.pov -xm CST -xs
obabel -:"OCC(O)CO glycerol" --gen3d -O glycerol_transparent.pov -xt
