// text: three strings in POV-Ray's own fonts. Times Roman, thick and turned so that its walls show
// (straight pieces and quadratic arcs, kerned pairs AV and Wa); Cyrvetic laid back and tilted, with
// an offset between its letters; Crystal standing upright, turned about two axes. A slab with a
// word cut out of it exercises the glyphs' inside test.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <2.2, 2.5, -5.5> look_at <2.0, 0.6, 0> angle 50 }
light_source { <-6, 12, -14> rgb 1 }
light_source { <8, 6, -4> rgb 0.4 }
plane { y, -0.6 pigment { checker rgb 0.8 rgb 0.55 scale 0.5 } }
text {
  ttf "timrom.ttf" "AVery Wavy" 0.6, 0
  pigment { rgb <1, 0.55, 0.2> } finish { phong 0.6 }
  rotate -25*y translate <-0.6, 0.2, 0>
}
text {
  ttf "cyrvetic.ttf" "POV-Ray 3.7" 0.25, <0.02, 0, 0>
  pigment { rgb <0.3, 0.6, 1> }
  rotate <60, 0, 8> translate <0.2, -0.55, -1.5>
}
text {
  ttf "crystal.ttf" "Glass & @%!" 0.4, 0
  pigment { rgb <0.3, 1, 0.4> }
  scale 0.8 rotate <0, 30, -10> translate <1.8, 1.4, 0.8>
}
difference {
  box { <-0.1, -0.15, 0>, <2.3, 0.9, 0.2> }
  text { ttf "timrom.ttf" "Cut" 0.4, 0 scale 0.9 translate <0.3, 0, -0.1> }
  pigment { rgb <0.85, 0.8, 0.9> }
  scale 0.7 rotate -15*y translate <2.5, 0.45, -1.3>
}
