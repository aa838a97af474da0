// A corridor of two parallel mirrors under an explicit max_trace_level 12 and adc_bailout 0.1:
// above, mirrors of reflection 0.95 repeat the posts until trace level 12 returns black; below,
// mirrors of reflection 0.6 stop sooner, once a ray's weight falls under adc_bailout.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 12 adc_bailout 0.1 }
camera { location <-0.7, 1.6, -4> look_at <1, 1.3, 0> angle 75 }
light_source { <0, 10, -6> color rgb 1 }
background { color rgb <0.5, 0.6, 0.7> }
plane { y, 0 pigment { color rgb <0.4, 0.5, 0.4> } }
#declare Strong = finish { ambient 0 diffuse 0.1 reflection 0.95 };
#declare Weak = finish { ambient 0 diffuse 0.1 reflection 0.6 };
box { <-1.1, 1.5, -40>, <-1, 8, 40> pigment { color rgb 0.05 } finish { Strong } }
box { < 1, 1.5, -40>, < 1.1, 8, 40> pigment { color rgb 0.05 } finish { Strong } }
box { <-1.1, 0, -40>, <-1, 1.5, 40> pigment { color rgb 0.05 } finish { Weak } }
box { < 1, 0, -40>, < 1.1, 1.5, 40> pigment { color rgb 0.05 } finish { Weak } }
sphere { <0, 1.5, 0>, 0.3 pigment { color rgb <1, 0.3, 0.1> } finish { ambient 0.3 } }
cylinder { <0, 0, 0>, <0, 1.2, 0>, 0.1 pigment { color rgb <0.2, 0.4, 1> } }
