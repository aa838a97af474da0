#version 3.7;
// A medium samples by method 1, 2 or 3.
#declare M = media { method 4 }  // expect error: 3:22 method
