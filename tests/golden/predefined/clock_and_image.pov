#version 3.7;
// Built-in variables for a still image rendered at +W8 +H8 (as the golden runner renders).
#macro P(Name, V) #debug concat(Name, " = ", str(V, 0, 3), "\n") #end
P("clock", clock)                    // expect: clock = 0.000
P("clock_on", clock_on)              // expect: clock_on = 0.000
P("clock_delta", clock_delta)        // expect: clock_delta = 0.000
P("frame_number", frame_number)      // expect: frame_number = 0.000
P("initial_clock", initial_clock)    // expect: initial_clock = 0.000
P("final_clock", final_clock)        // expect: final_clock = 0.000
P("initial_frame", initial_frame)    // expect: initial_frame = 0.000
P("final_frame", final_frame)        // expect: final_frame = 0.000
P("image_width", image_width)        // expect: image_width = 8.000
P("image_height", image_height)      // expect: image_height = 8.000
P("version", version)                // expect: version = 3.700
#debug concat("input_file_name = ", input_file_name, "\n")   // expect: input_file_name = clock_and_image.pov
