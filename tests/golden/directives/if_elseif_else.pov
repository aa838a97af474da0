#version 3.7;
// #if / #elseif / #else / #end; any non-zero value is true; skipped branches may hold anything.
#for (I, 0, 3)
  #if (I = 0)
    #debug "zero\n"
  #elseif (I = 1)
    #debug "one\n"
  #elseif (I = 2)
    #debug "two\n"
  #else
    #debug "many\n"
  #end
#end
// expect: zero
// expect: one
// expect: two
// expect: many
#if (-0.5) #debug "-0.5 is true\n" #end                 // expect: -0.5 is true
#if (0) #debug "0 is true\n" #else #debug "0 is false\n" #end  // expect: 0 is false
#if (1e-11) #debug "1e-11 is true\n" #else #debug "1e-11 is false\n" #end  // expect: 1e-11 is false
#if (1e-9) #debug "1e-9 is true\n" #else #debug "1e-9 is false\n" #end    // expect: 1e-9 is true
#if (0)
  #declare Q = Undefined_Thing + ;
  this is not parsed at all { ]
#else
  #debug "skipped branch ignored\n"                     // expect: skipped branch ignored
#end
#if (1)
  #if (0)
    #debug "inner true\n"
  #else
    #debug "inner else\n"                               // expect: inner else
  #end
#end
