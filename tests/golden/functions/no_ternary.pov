#version 3.7;
// '?:' is not part of the function language.
#declare F = function { x > 0 ? 1 : 2 }
// expect error: 3:31
