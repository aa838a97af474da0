#!/bin/sh
# Writes this folder's scenes with Jmol (Debian: jmol; xvfb for its window), at 320x240 as the
# reference harness renders them. Each scene also gets a .pov.ini from Jmol.
set -e
cd "$(dirname "$0")"
xvfb-run -a jmol -n -g320x240 -s make_scenes.spt
