#version 3.7;
#declare F = function(a, b) { a*10 + b }
#declare G = F(1);
// expect error: 3:17
