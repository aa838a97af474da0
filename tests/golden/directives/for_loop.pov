#version 3.7;
// #for (Identifier, Start, End [, Step]): End is inclusive, Step defaults to 1, a negative Step counts
// down, and the counter keeps the value that ended the loop.
#for (I, 1, 3)
  #debug concat("up ", str(I, 0, 0), "\n")
#end
// expect: up 1
// expect: up 2
// expect: up 3
#debug concat("after: I=", str(I, 0, 0), "\n")              // expect: after: I=4
#for (J, 10, 0, -4)
  #debug concat("down ", str(J, 0, 0), "\n")
#end
// expect: down 10
// expect: down 6
// expect: down 2
#debug concat("after: J=", str(J, 0, 0), "\n")              // expect: after: J=-2
#for (K, 0, 1, 0.25)
  #debug concat("step ", str(K, 0, 2), "\n")
#end
// expect: step 0.00
// expect: step 0.25
// expect: step 0.50
// expect: step 0.75
// expect: step 1.00
#for (L, 5, 4)
  #debug "never\n"
#end
#debug concat("empty loop: L=", str(L, 0, 0), "\n")         // expect: empty loop: L=5
#declare Last = 3;
#for (M, 1, Last)
  #declare Last = 10;
  #debug concat("M=", str(M, 0, 0), "\n")
#end
// expect: M=1
// expect: M=2
// expect: M=3
