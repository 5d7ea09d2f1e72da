# A vase for meshtex-revolve: one "radius height" pair per line, from the
# centre of the base (radius 0: a pole) up to the open lip. Meant as control
# points of a smooth curve: meshtex-revolve --smooth catmull-rom.
0     0      # centre of the base
0.8   0      # edge of the foot
1.15  0.5    # belly
1.05  1.3
0.6   2.0    # shoulder
0.42  2.5    # neck
0.5   2.9
0.7   3.1    # lip
