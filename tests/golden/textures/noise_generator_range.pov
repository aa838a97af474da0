#version 3.7;
// noise_generator is 1, 2 or 3 (0: the scene's).
#declare P = pigment { bozo noise_generator 4 }  // expect error: 3:29 noise_generator
