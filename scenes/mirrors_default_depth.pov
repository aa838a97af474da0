// Two mirror spheres almost touching, a small lit sphere before their gap: near the gap rays bounce
// between them many times, and POV-Ray's default max_trace_level (5) ends each series (with black).
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 1, 0> angle 45 }
light_source { <-1, 10, -4> color rgb 1 }
background { color rgb <0.5, 0.6, 0.7> }
plane { y, 0 pigment { checker color rgb <0.8, 0.8, 0.7>, color rgb <0.2, 0.4, 0.3> } }
sphere { <-1.1, 1, 0>, 1 pigment { color rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.9 } }
sphere { < 1.1, 1, 0>, 1 pigment { color rgb 0.05 } finish { ambient 0 diffuse 0.1 reflection 0.9 } }
sphere { <0, 1, -0.9>, 0.15 pigment { color rgb <1, 0.3, 0.1> } finish { ambient 0.3 } }
