#version 3.7;
// #local in an include file is local to that file: it hides a global of the same name until the
// end of the file and is destroyed there. #declare in it is global.
#declare Shadow = "main's";
#declare Counter = 0;
#include "local_inside.inc"          // expect: inside: Shadow=include's IncLocal=100
#debug concat("after: Shadow=", Shadow, "\n")       // expect: after: Shadow=main's
#ifdef (IncLocal)
  #debug "IncLocal leaked\n"
#else
  #debug "IncLocal is gone\n"        // expect: IncLocal is gone
#end
#debug concat("IncGlobal=", str(IncGlobal, 0, 0), "\n")    // expect: IncGlobal=101
#include "local_inside.inc"          // expect: inside: Shadow=include's IncLocal=100
#debug concat("Counter=", str(Counter, 0, 0), "\n")        // expect: Counter=2
