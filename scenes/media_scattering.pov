// Scattering in the scene's media: a spotlight's cone lit in a Mie-hazy atmosphere (only the
// stretch of each ray inside the cone samples the light), a sphere's shadow cut out of the beam,
// and a shadowless fill light that lights the surfaces but no medium.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 2, -8> look_at <0, 1.5, 0> }
media { scattering { 2, 0.05 } }
light_source { <0, 6, 0> rgb 3 spotlight point_at 0 radius 10 falloff 20 }
light_source { <-4, 4, -6> rgb 0.3 shadowless }
plane { y, 0 pigment { rgb 0.7 } hollow }
sphere { <0, 2.5, 0>, 0.7 pigment { rgb <1, 0.3, 0.2> } }
