#version 3.7;
// A #macro with an existing name replaces the old definition; #undef removes a macro.
#macro Say() #debug "first definition\n" #end
Say()                                          // expect: first definition
#macro Say() #debug "second definition\n" #end
Say()                                          // expect: second definition
#undef Say
#ifndef (Say) #debug "Say is undefined\n" #end // expect: Say is undefined
#macro Later() Helper() #end
#macro Helper() #debug "helper defined after its caller\n" #end
Later()                                        // expect: helper defined after its caller
