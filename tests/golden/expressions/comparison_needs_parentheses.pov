#version 3.7;
// POV-Ray reads comparisons, '&', '|' and '?:' only inside parentheses.
#declare A = (1 < 2) + (3 > 4 ? 10 : 20);
#debug concat(str(A, 0, 0), "\n")  // expect: 21
#declare B = 1 < 2;  // expect error: 5:16 needs
