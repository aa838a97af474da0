// A hollow sphere of absorbing, emitting and Henyey-Greenstein scattering media over a checker
// floor: the light it scatters comes through its own medium (shadow rays from each sample are
// dimmed on their way out), and its shadow on the floor is the medium's extinction.
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 1, -6> look_at 0 }
light_source { <5, 8, -4> rgb 1 }
plane { y, -1.5 pigment { checker rgb 1 rgb 0.2 } hollow }
sphere { 0, 1.5 pigment { rgbf 1 } hollow
  interior { media { absorption <0.3, 0.6, 0.9> emission 0.05 scattering { 5, 0.4 eccentricity 0.6 } } } }
