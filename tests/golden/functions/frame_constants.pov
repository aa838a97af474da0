#version 3.7;
// A function may name the picture's size and the animation's clock and frame numbers: constants
// fixed when the function is declared (gamma_showcase.pov's stripes use image_height).
#declare F = function { image_height * 100 + image_width + x }
#declare G = function { clock + clock_delta + initial_clock + final_clock + frame_number + initial_frame + final_frame + y }
#debug concat("F ", str(F(0.5, 0, 0), 0, 3), "\n")   // expect: F 808.500
#debug concat("G ", str(G(0, 0.25, 0), 0, 3), "\n")   // expect: G 0.250
