// Camera set up from up, right, direction, sky and angle rather than from look_at alone,
// reference: --tolerance 0.0045 --max-fraction 0.0002
// seen from below a tilted horizon; #declare'd values and vector arithmetic.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light rgb <0.8, 0.9, 1.0> }
#declare Target = <0, 0.5, 0>;
#declare Radius = 0.75;
camera {
  location <3, 4, -6>
  sky <0.3, 1, 0>
  up y
  right x*4/3
  direction 2*z
  look_at Target
  angle 40
}
light_source { <10, 12, -8>, rgb <1, 1, 1> }
plane { <0, 1, 0>, -Radius pigment { color rgb <0.6, 0.6, 0.5> } }
plane { z, 4 pigment { color rgb <0.3, 0.4, 0.6> } }
sphere { Target, Radius pigment { color rgb <0.8, 0.8, 0.2> } }
sphere { Target + <1.6, 0, 0.5>, Radius/2 pigment { rgb <0.2, 0.8, 0.8> } }
sphere { Target - <1.6, 0, -0.5>, Radius*0.6 pigment { rgb <0.8, 0.2, 0.8> } finish { ambient 0 diffuse 0.9 } }
