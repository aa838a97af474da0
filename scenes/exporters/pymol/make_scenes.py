"""Writes this folder's scenes with PyMOL's POV-Ray exporter (Debian: pymol), as a user would:
cmd.get_povray() returns a header and a body, written one after the other into a .pov file.
The molecule is a 20-residue peptide PyMOL builds itself (cmd.fab), so that nothing is downloaded.

    cd scenes/exporters/pymol && /usr/bin/python3 -m pymol -cq make_scenes.py
"""

from pymol import cmd


def write(name):
    header, body = cmd.get_povray()
    with open(name + '.pov', 'w') as out:
        out.write(header + body)


cmd.fab('ACDEFGHIKLMNPQRSTVWY', 'peptide', ss=1)  # ss=1: an alpha helix
cmd.viewport(320, 240)
cmd.orient()

views = [
    ('sticks', lambda: cmd.show('sticks')),
    ('spheres', lambda: cmd.show('spheres')),
    ('cartoon', lambda: cmd.show('cartoon')),
    ('surface', lambda: cmd.show('surface')),
    ('transparent_surface_over_sticks', lambda: (cmd.show('sticks'), cmd.show('surface'),
                                                 cmd.set('transparency', 0.5))),
    ('lines_and_ribbon', lambda: (cmd.show('lines'), cmd.show('ribbon'))),
]
for name, show in views:
    cmd.hide('everything')
    cmd.set('transparency', 0.0)
    show()
    write(name)

# An orthoscopic view of the spheres, as PyMOL's "orthoscopic" setting gives it.
cmd.hide('everything')
cmd.show('spheres')
cmd.set('orthoscopic', 1)
write('spheres_orthoscopic')
