#version 3.7;
// text { internal N ... }: POV-Ray 3.7's built-in fonts (povlogo, timrom, cyrvetic, crystal); a
// number out of range means the first.
#declare A = text { internal 1 "POV-Ray" 0.25, 0 }
#declare B = text { internal 7 "POV-Ray" 0.25, 0 }
#declare C = sphere { 0, 1 no_radiosity }
#debug "read\n"   // expect: read
