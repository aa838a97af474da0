#version 3.7;
#declare S = spline { linear_spline }
// expect error: 2:37 at least one entry
