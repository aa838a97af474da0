#version 3.7;
// A macro called from another macro sees the caller's locals; #declare of such a name assigns the
// caller's local, while #local creates a new one in the inner macro only.
#macro Inner()
  #declare D = D + 1;
  #local E = 100;
  #debug concat("Inner: D=", str(D, 0, 0), " E=", str(E, 0, 0), "\n")    // expect: Inner: D=2 E=100
#end
#macro Outer()
  #local D = 1;
  #local E = 7;
  Inner()
  #debug concat("Outer: D=", str(D, 0, 0), " E=", str(E, 0, 0), "\n")    // expect: Outer: D=2 E=7
#end
Outer()
#ifdef (D) #debug "D is global\n" #else #debug "D is not defined here\n" #end   // expect: D is not defined here
#ifndef (E) #debug "E is not defined here\n" #end                              // expect: E is not defined here
