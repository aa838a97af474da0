#version 3.7;
#declare F = function { x / 0 }
// expect error: 2:27 division by zero
