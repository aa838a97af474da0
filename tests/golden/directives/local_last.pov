#version 3.7;
// An include file ending in `#local X = OBJECT`, no ';': the file and its scope end while the
// value is read, and X goes with them (language/macros/local.pov).
#include "local_last.inc"
#ifdef (LastItem)
  #debug "LastItem leaked\n"
#else
  #debug "LastItem is gone\n"   // expect: LastItem is gone
#end
