#version 3.7;
// #switch with #case, #range (both ends inclusive), #break and #else.
#for (I, -1, 6)
  #switch (I)
    #case (0)
      #debug concat(str(I, 0, 0), ": case 0\n")
    #break
    #case (1)
      #debug concat(str(I, 0, 0), ": case 1\n")
    #break
    #range (2, 4)
      #debug concat(str(I, 0, 0), ": range 2..4\n")
    #break
    #else
      #debug concat(str(I, 0, 0), ": else\n")
  #end
#end
// expect: -1: else
// expect: 0: case 0
// expect: 1: case 1
// expect: 2: range 2..4
// expect: 3: range 2..4
// expect: 4: range 2..4
// expect: 5: else
// expect: 6: else
#switch (0.5)
  #case (0.5 + 1e-11)
    #debug "0.5 matches 0.5+1e-11\n"      // expect: 0.5 matches 0.5+1e-11
  #break
  #else
    #debug "no match\n"
#end
#switch (2.5)
  #range (2, 3) #debug "2.5 in range 2..3\n" #break   // expect: 2.5 in range 2..3
#end
#switch (7)
  #case (1) #debug "not printed\n" #break
#end
#debug "switch without a match does nothing\n"        // expect: switch without a match does nothing
