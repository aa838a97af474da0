#version 3.7;
// #while re-evaluates its condition before each pass; a false condition skips the body entirely.
#declare I = 0;
#while (I < 4)
  #debug concat("I=", str(I, 0, 0), "\n")
  #declare I = I + 1;
#end
// expect: I=0
// expect: I=1
// expect: I=2
// expect: I=3
#debug concat("after: I=", str(I, 0, 0), "\n")       // expect: after: I=4
#while (0)
  #debug "never\n"
#end
#declare S = "";
#while (strlen(S) < 5)
  #declare S = concat(S, "*");
#end
#debug concat(S, "\n")                               // expect: *****
