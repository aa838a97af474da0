// Layered textures and see-through pigments: a checker of opaque and fully transmitting squares
// laid over a plain texture, a filtering layer that tints the one beneath, and surfaces whose
// pigment has filter or transmit showing the objects behind them.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2.5, -7> look_at <0, 0.9, 0> angle 50 }
light_source { <-5, 9, -7> color rgb 1 }
background { color rgb <0.45, 0.55, 0.7> }
plane { y, 0 pigment { color rgb <0.8, 0.78, 0.7> } }
sphere { <-2.2, 1, 0>, 1
  texture { pigment { color rgb <0.9, 0.5, 0.1> } }
  texture { pigment { checker color rgb <0.1, 0.2, 0.6>, color rgbt <0, 0, 0, 1> scale 0.35 } }
}
sphere { 0, 1
  texture { pigment { color rgb 0.9 } finish { ambient 0.2 } }
  texture { pigment { gradient y color_map { [0 rgbf <1, 0.2, 0.2, 1>] [1 rgbf <0.2, 0.2, 1, 0.3>] } scale 2 translate -y } }
  translate y
}
// A column behind two panes: one filters (tints what is behind it), one transmits.
cylinder { <2.2, 0, 1.5>, <2.2, 2.2, 1.5>, 0.35 pigment { color rgb <0.9, 0.9, 0.2> } }
box { <1.5, 0, -0.3>, <2.2, 2, -0.25> pigment { color rgbf <0.2, 0.6, 1, 0.7> } }
box { <2.2, 0, -0.3>, <2.9, 2, -0.25> pigment { color rgbt <0.2, 0.6, 1, 0.7> } }
