#version 3.7;
global_settings { assumed_gamma 1 }

// Iridescence: the film tints each light's diffuse and highlights, and what the surface mirrors;
// a plain film, a turbulent one, and one that reflects the checkered floor.
camera { location <0, 2.5, -7> look_at <0, 0.8, 0> angle 45 }
light_source { <-5, 8, -6> color rgb 1 }
light_source { <6, 3, -4> color rgb 0.4 }
plane { y, 0 pigment { checker rgb <0.8, 0.3, 0.2> rgb <0.2, 0.4, 0.8> } }

sphere { <-2.1, 1, 0>, 1
  pigment { rgb 0.9 }
  finish { diffuse 0.6 phong 0.8 irid { 0.6 thickness 0.4 } }
}
sphere { <0, 1, 0>, 1
  pigment { rgb <0.9, 0.85, 0.7> }
  finish { diffuse 0.5 specular 0.6 roughness 0.02 irid { 0.4 thickness 1.2 turbulence 0.5 } }
}
sphere { <2.1, 1, 0>, 1
  pigment { rgb 0.2 }
  finish { diffuse 0.4 reflection 0.6 irid { 0.8 thickness 0.3 turbulence 0.2 } }
}
