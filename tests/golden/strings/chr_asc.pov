#version 3.7;
// chr(N) makes a one-character string; asc(S) gives the code of the first character of S.
#debug concat(chr(72), chr(105), chr(33), "\n")                       // expect: Hi!
#debug concat(str(asc("ABC"), 0, 0), " ", str(asc("a"), 0, 0), " ", str(asc(" "), 0, 0), "\n")   // expect: 65 97 32
#debug concat(str(asc(chr(126)), 0, 0), " ", str(asc("\t"), 0, 0), " ", str(asc("\n"), 0, 0), "\n")  // expect: 126 9 10
#declare S = "";
#for (C, 65, 70)
  #declare S = concat(S, chr(C));
#end
#debug concat(S, "\n")                                                 // expect: ABCDEF
#debug concat("[", chr(32), "]", chr(65.9), "\n")                      // expect: [ ]A
