#version 3.7;
#declare F = function(a, b) { a*10 + b }
#declare G = function { F(x) }
// expect error: 3:25
