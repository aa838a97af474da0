#version 3.7;
// A macro defined in an include file can be called after that file has ended.
#include "tools.inc"                                  // expect: Triple inside the include: 9
#debug concat(str(Triple(7), 0, 0), "\n")            // expect: 21
Describe("from the main file")                       // expect: [from the main file]
#ifndef (IncludeOnly) #debug "IncludeOnly is gone\n" #end   // expect: IncludeOnly is gone
