#version 3.7;
// Two boxes whose tops coincide: POV-Ray sees one or the other pixel by pixel, by where the ray
// enters each one's bounding box in single precision (render/hit_order.h).
global_settings { assumed_gamma 1 }
camera { location <0, 3, -0.01> look_at 0 angle 60 }
light_source { <100, 400, -600> color rgb 1 }
box { <-2, -1, -2>, <0, 0, 0> pigment { rgb <1, 0, 0> } }
box { <-8, -0.25, -8>, <8, 0.25, 8> translate -0.25 * y pigment { rgb <0, 1, 0> } }
box { <0.5, -1, 0.5>, <2, 0, 2> pigment { rgb <0, 0, 1> } }
