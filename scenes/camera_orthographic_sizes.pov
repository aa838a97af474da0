// Orthographic cameras sized as POV-Ray sizes them: with an angle, or with neither up nor right,
// right and up grow to show what the perspective camera would at the look_at point; a declared
// camera is used as it was declared, not sized again.
// reference: --tolerance 0.0045 --max-fraction 0.0002
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Diagonal = camera {
  orthographic
  location <20, 20, -20>
  right x * image_width / image_height
  look_at <0, 0.5, 0>
  angle 20
}
camera { Diagonal }
light_source { <-10, 30, -20> color rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
#for (I, -3, 3)
  #for (J, -3, 3)
    box { <I - 0.3, 0, J - 0.3>, <I + 0.3, 0.4 + 0.1 * (I + J + 6), J + 0.3> pigment { rgb <0.5 + I / 7, 0.6, 0.5 + J / 7> } }
  #end
#end
plane { y, 0 pigment { checker rgb 0.9 rgb 0.6 } }
