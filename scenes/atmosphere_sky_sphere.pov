// sky_sphere: two pigments, the front one (written last) partly transmitting, with emission and a
// rotation; rays that leave the scene, directly and through a reflection, show it in place of the
// background.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -5> look_at <0, 1.2, 0> angle 70 }
light_source { <5, 10, -5> color rgb 1 }
background { rgb <1, 0, 0> }  // hidden behind the opaque sky
sky_sphere {
  pigment { gradient y color_map { [0 rgb <0.9, 0.6, 0.3>] [0.3 rgb <0.2, 0.3, 0.9>] [1 rgb <0.05, 0.05, 0.4>] } }
  pigment { bozo scale 0.2 color_map { [0.5 rgbt <1, 1, 1, 1>] [0.7 rgbt <1, 1, 1, 0.3>] [1 rgb 1] } }
  emission rgb <1, 0.95, 0.9>
  rotate 20*z
}
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.3, 0.2> } finish { reflection 0.3 } }
plane { y, 0 pigment { checker rgb 0.8 rgb 0.3 } }
