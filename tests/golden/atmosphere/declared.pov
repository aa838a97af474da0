#version 3.7;
// fog, rainbow and sky_sphere as values: declared, copied into a new block that changes them, and
// used as statements; a colour identifier is a fog's colour, a bare float its distance. (A rainbow
// copied by `rainbow { R }` crashes POV-Ray 3.7.0.10 as it ends, so none is here.)
#declare C = rgbt <0.5, 0.6, 0.7, 0.2>;
#declare F = fog { C distance 10 turbulence 0.5 octaves 3 omega 0.4 lambda 2.5 turb_depth 0.2 }
fog { F fog_type 2 fog_offset 1 fog_alt 3 up <0, 1, 1> rotate 10*x }
fog { 5 rgb 1 }
#declare R = rainbow { angle 42.5 width 5 arc_angle 120 falloff_angle 30 distance 100 jitter 0.01
  direction <-0.2, -0.2, 1> up y color_map { [0 rgbt <1, 0, 0, 1>] [0.5 rgb <0, 1, 0>] [1 rgbt <0, 0, 1, 1>] } }
rainbow { angle 40 width 10 direction -z color_map { [0 rgb 1] [1 rgb 0] } }
#declare S = sky_sphere { pigment { gradient y color_map { [0 rgb 0] [1 rgb 1] } } }
sky_sphere { S pigment { rgbt <1, 1, 1, 0.5> } emission rgb 0.8 scale 2 rotate 30*y translate y }
#debug "read\n"   // expect: read
