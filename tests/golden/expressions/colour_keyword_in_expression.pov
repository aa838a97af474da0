#version 3.7;
// A colour keyword cannot stand inside an expression; declare the colour first.
#declare My = rgb <0.2, 0.4, 0.6>;
#declare White = rgb 1;
#debug concat(vstr(3, My + White, ",", 0, 1), "\n")          // expect: 1.2,1.4,1.6
#declare Bad = My + rgb 1;                                    // expect error: 6:21
