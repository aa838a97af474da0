#version 3.7;
#declare A = 1;
#declare F = function(A) { A }
// expect error: 3:23
