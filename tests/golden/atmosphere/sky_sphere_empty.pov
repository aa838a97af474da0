#version 3.7;
// A sky_sphere needs at least one pigment.
sky_sphere { emission rgb 1 }   // expect error: 3:29 Empty sky_sphere
