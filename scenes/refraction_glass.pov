// Refraction: a glass sphere (rgbf pigment, interior ior 1.5) bending a checkered floor and wall, a
// right-angled glass prism whose long face turns the view through 90 degrees by total internal
// reflection (it shows the red post to its right), and a transmitting (rgbt) sphere of ior 1 that
// lets rays through unbent; rays that leave the scene see the background.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.6, -7> look_at <0, 1, 0> angle 50 }
light_source { <-4, 9, -8> color rgb 1 }
background { color rgb <0.35, 0.45, 0.6> }
plane { y, 0 pigment { checker color rgb 0.85, color rgb <0.25, 0.3, 0.45> scale 0.5 } }
box { <-5, 0, 3>, <5, 2.5, 3.1> pigment { checker color rgb <0.9, 0.8, 0.3>, color rgb <0.6, 0.2, 0.1> scale 0.5 } }
sphere { <-2.2, 1, 0>, 1
  pigment { color rgbf <1, 1, 1, 0.95> }
  finish { ambient 0 diffuse 0.05 }
  interior { ior 1.5 }
}
// The prism: the part of a cube with z < x. Seen from the front, its long face meets rays at 47 to
// 54 degrees, beyond the critical angle of glass (41.8 degrees), and sends them out to the right.
intersection {
  box { -0.75, 0.75 }
  plane { <-1, 0, 1>, 0 }
  pigment { color rgbf <0.95, 1, 0.95, 0.9> }
  finish { ambient 0 diffuse 0.05 }
  interior { ior 1.5 }
  translate <0.3, 0.75, 0>
}
cylinder { <2.3, 0, -0.2>, <2.3, 2, -0.2>, 0.25 pigment { color rgb <0.9, 0.1, 0.1> } }
sphere { <-0.8, 0.4, -2.5>, 0.4 pigment { color rgbt <0.3, 0.6, 1, 0.7> } }
