#version 3.7;
// arc_angle and falloff_angle take 0 to 360 degrees.
rainbow { direction z arc_angle 400 }   // expect error: 3:33 Illegal arc angle
