#version 3.7;
// Built-in vectors x, y, z (3-d), t (4-d), u and v (2-d).
#debug concat("x=", vstr(3, x, ",", 0, 0), " y=", vstr(3, y, ",", 0, 0), " z=", vstr(3, z, ",", 0, 0), "\n")   // expect: x=1,0,0 y=0,1,0 z=0,0,1
#debug concat("t=", vstr(4, t, ",", 0, 0), " u=", vstr(2, u, ",", 0, 0), " v=", vstr(2, v, ",", 0, 0), "\n")   // expect: t=0,0,0,1 u=1,0 v=0,1
#debug concat(vstr(3, 2 * x - 3 * z, ",", 0, 0), "\n")                          // expect: 2,0,-3
#debug concat(vstr(4, x + t, ",", 0, 0), "\n")                                  // expect: 1,0,0,1
