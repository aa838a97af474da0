#version 3.7;
// After a declared camera's name only transformations may follow: POV-Ray 3.7 stops at anything else.
#declare C = camera { location <0, 0, -10> look_at 0 }
camera { C rotate 10*y translate x }
camera { C location <0, 0, -5> }
// expect error: 5:12
