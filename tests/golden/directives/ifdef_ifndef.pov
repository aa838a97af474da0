#version 3.7;
// #ifdef / #ifndef with #else and #elseif, on plain identifiers, macros and array elements.
#declare Here = 1;
#ifdef (Here) #debug "Here: defined\n" #end                        // expect: Here: defined
#ifdef (Nowhere) #debug "Nowhere: defined\n" #else #debug "Nowhere: not defined\n" #end  // expect: Nowhere: not defined
#ifndef (Nowhere) #debug "ifndef Nowhere: taken\n" #end            // expect: ifndef Nowhere: taken
#ifndef (Here) #debug "ifndef Here: taken\n" #else #debug "ifndef Here: else\n" #end     // expect: ifndef Here: else
#ifdef (Nowhere)
  #debug "first\n"
#elseif (Here = 1)
  #debug "elseif taken\n"                                          // expect: elseif taken
#else
  #debug "else\n"
#end
#macro Mac() #end
#ifdef (Mac) #debug "macro: defined\n" #end                        // expect: macro: defined
#declare Arr = array[3];
#declare Arr[1] = 5;
#ifdef (Arr[0]) #debug "Arr[0]: defined\n" #else #debug "Arr[0]: not defined\n" #end     // expect: Arr[0]: not defined
#ifdef (Arr[1]) #debug "Arr[1]: defined\n" #else #debug "Arr[1]: not defined\n" #end     // expect: Arr[1]: defined
