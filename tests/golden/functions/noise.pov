#version 3.7;
// POV-Ray's noise generators through f_noise_generator, f_noise3d and f_snoise3d, and vturbulence.
#include "functions.inc"
#macro Show(P)
#debug concat(str(f_noise_generator(P.x, P.y, P.z, 1), 0, 6), " ", str(f_noise_generator(P.x, P.y, P.z, 2), 0, 6), " ",
              str(f_noise_generator(P.x, P.y, P.z, 3), 0, 6), " ", str(f_noise3d(P.x, P.y, P.z), 0, 6), " ",
              str(f_snoise3d(P.x, P.y, P.z), 0, 6), "\n")
#end
Show(<0.3, -0.7, 0.45>)  // expect: 0.605693 0.567308 0.388761 0.567308 0.134616
Show(<12.5, 3.25, -7.75>)  // expect: 0.232512 0.384503 0.349116 0.384503 -0.230993
Show(<-100.1, 0.001, 55.5>)  // expect: 0.804443 0.664667 0.272147 0.664667 0.329334
Show(<0, 0, 0>)  // expect: 0.056580 0.298322 0.511354 0.298322 -0.403355
Show(<1e-3, -2.5, 1000.75>)  // expect: 1.000000 0.776571 0.548060 0.776571 0.553142
#declare V = vturbulence(2, 0.5, 6, <0.3, -0.7, 0.45>);
#debug concat(vstr(3, V, " ", 0, 6), "\n")  // expect: 0.226673 -0.003296 -0.115483
#declare V = vturbulence(3, 0.25, 2, <-12.5, 7.1, 0.25>);
#debug concat(vstr(3, V, " ", 0, 6), "\n")  // expect: 0.162463 -0.300650 -0.302979
#declare V = vturbulence(2, 0.5, 1, <5.5, 5.5, 5.5>);
#debug concat(vstr(3, V, " ", 0, 6), "\n")  // expect: 0.342638 0.024872 0.033709
