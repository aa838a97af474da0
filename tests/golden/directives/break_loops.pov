#version 3.7;
// #break (3.7) ends the innermost #while, #for or macro.
#declare I = 0;
#while (1)
  #declare I = I + 1;
  #if (I = 3) #break #end
#end
#debug concat("while stopped at ", str(I, 0, 0), "\n")            // expect: while stopped at 3
#for (J, 1, 10)
  #if (J * J > 20) #break #end
  #declare Last = J;
#end
#debug concat("for: last J with J*J<=20 is ", str(Last, 0, 0), "\n")  // expect: for: last J with J*J<=20 is 4
#for (A, 1, 3)
  #for (B, 1, 3)
    #if (B = 2) #break #end
    #debug concat(str(A, 0, 0), "-", str(B, 0, 0), "\n")
  #end
#end
// expect: 1-1
// expect: 2-1
// expect: 3-1
#macro Early(V)
  #debug "macro start\n"
  #if (V) #break #end
  #debug "macro end\n"
#end
Early(1)                  // expect: macro start
Early(0)                  // expect: macro start
                          // expect: macro end
#debug "done\n"           // expect: done
