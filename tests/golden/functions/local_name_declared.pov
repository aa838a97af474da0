#version 3.7;
#declare i = 1;
#declare F = function { sum(i, 1, 3, i) }
// expect error: 3:29
