#version 3.7;
// #undef removes an identifier; inside a macro it removes the most local version only.
#declare X = 1;
#ifdef (X) #debug "X defined\n" #end                   // expect: X defined
#undef X
#ifndef (X) #debug "X undefined\n" #end                // expect: X undefined
#declare X = "back";
#debug concat("X=", X, "\n")                           // expect: X=back
#declare Y = 1;
#macro M()
  #local Y = 2;
  #debug concat("local Y=", str(Y, 0, 0), "\n")       // expect: local Y=2
  #undef Y
  #debug concat("after #undef: Y=", str(Y, 0, 0), "\n") // expect: after #undef: Y=1
#end
M()
#debug concat("global Y=", str(Y, 0, 0), "\n")        // expect: global Y=1
#undef Y
#ifdef (Y) #debug "Y still defined\n" #else #debug "Y gone\n" #end   // expect: Y gone
