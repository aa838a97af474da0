#version 3.7;
// Inside a macro, #local creates an identifier that dies at the macro's #end and hides a global of
// the same name; #declare of an existing name assigns the most local version; #declare of a new
// name creates a global.
#declare G = 1;
#macro M()
  #local L = 10;
  #local G = 2;
  #debug concat("in M: G=", str(G, 0, 0), " L=", str(L, 0, 0), "\n")   // expect: in M: G=2 L=10
  #declare G = 3;
  #debug concat("in M after #declare: G=", str(G, 0, 0), "\n")          // expect: in M after #declare: G=3
  #declare NewGlobal = 5;
#end
M()
#debug concat("after M: G=", str(G, 0, 0), "\n")                         // expect: after M: G=1
#ifdef (L)
  #debug "L leaked\n"
#else
  #debug "L is gone\n"                                                   // expect: L is gone
#end
#debug concat("NewGlobal=", str(NewGlobal, 0, 0), "\n")                  // expect: NewGlobal=5
M()                                                                      // expect: in M: G=2 L=10
                                                                         // expect: in M after #declare: G=3
#debug concat("after second M: G=", str(G, 0, 0), "\n")                  // expect: after second M: G=1
