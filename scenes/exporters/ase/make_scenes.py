#!/usr/bin/env python3
"""Writes this folder's scenes with ASE's POV-Ray exporter (Debian: python3-ase), as a user would:
ase.io.write(name + '.pov', atoms, ...). Each writes a .pov and an .ini; the .pov files are kept
as the exporter wrote them, so that the reference harness tests what ASE really emits.

    /usr/bin/python3 scenes/exporters/ase/make_scenes.py     # run from anywhere; rewrites the scenes
"""

import os
from pathlib import Path

import numpy as np
from ase.build import bulk, fcc111, add_adsorbate, molecule
from ase.io import write
from ase.neighborlist import NeighborList, natural_cutoffs

HERE = Path(__file__).resolve().parent


def bonds(atoms):
    """Pairs of bonded atoms, as ASE's own documentation builds them for bondatoms."""
    cutoffs = natural_cutoffs(atoms)
    neighbours = NeighborList(cutoffs, self_interaction=False, bothways=False)
    neighbours.update(atoms)
    return [(a, b) for a in range(len(atoms)) for b in neighbours.get_neighbors(a)[0]]


def scene(name, atoms, **povray_settings):
    os.chdir(HERE)
    write(name + '.pov', atoms, povray_settings=povray_settings, rotation=ROTATIONS.get(name, '0x'))


ROTATIONS = {'benzene': '45x,30y', 'ethanol_sticks': '-60x,20y', 'slab_adsorbate': '-70x',
             'copper_cell': '10x,20y', 'water_fog': '30x', 'glass_molecule': '20x,40y'}

# Defaults: orthographic camera, one jittered 3x3 area light, the 'ase3' finish, transmit 1 background.
scene('benzene', molecule('C6H6'))

# Sticks: bonds as cylinders, a point light instead of the area light, the 'pale' finish.
ethanol = molecule('CH3CH2OH')
scene('ethanol_sticks', ethanol, bondatoms=bonds(ethanol), area_light=None,
      point_lights=[((3.0, 4.0, 30.0), 'White')], textures=['pale'] * len(ethanol), transparent=False)

# A slab with an adsorbate, its unit cell drawn as cylinders, a perspective camera.
slab = fcc111('Al', size=(3, 3, 2), vacuum=4.0)
add_adsorbate(slab, 'O', 1.5, 'fcc')
scene('slab_adsorbate', slab, camera_type='perspective', area_light=None,
      point_lights=[((5.0, 8.0, 40.0), 'White')], textures=['intermediate'] * len(slab), celllinewidth=0.08)

# A periodic crystal repeated, the cell drawn, the 'vmd' finish, no alpha.
copper = bulk('Cu', 'fcc', a=3.6, cubic=True).repeat((2, 2, 2))
scene('copper_cell', copper, area_light=None, point_lights=[((10.0, 10.0, 50.0), 'White')],
      textures=['vmd'] * len(copper), transparent=False, celllinewidth=0.04)

# Depth cueing (ASE's fog) over a small cluster of waters.
waters = molecule('H2O')
for shift in [(3, 0, 0), (0, 3, 0), (3, 3, 0), (0, 0, 3)]:
    w = molecule('H2O')
    w.translate(shift)
    waters += w
scene('water_fog', waters, depth_cueing=True, cue_density=0.02, area_light=None,
      point_lights=[((2.0, 3.0, 40.0), 'White')], textures=['jmol'] * len(waters), transparent=False)

# See-through atoms: transmittances and the 'glass' and 'glass2' finishes.
glassy = molecule('CH4')
scene('glass_molecule', glassy, area_light=None, point_lights=[((2.0, 3.0, 40.0), 'White')],
      textures=['glass', 'glass2', 'glass', 'glass2', 'ase2'], transmittances=[0.6, 0.3, 0.3, 0.3, 0.0],
      bondatoms=bonds(glassy), transparent=False)
