#version 3.7;
// Built-in float constants.
#debug concat("pi = ", str(pi, 0, 15), "\n")                                     // expect: pi = 3.141592653589793
#debug concat("true ", str(true, 0, 0), " yes ", str(yes, 0, 0), " on ", str(on, 0, 0), "\n")     // expect: true 1 yes 1 on 1
#debug concat("false ", str(false, 0, 0), " no ", str(no, 0, 0), " off ", str(off, 0, 0), "\n")  // expect: false 0 no 0 off 0
#debug concat("2*pi = ", str(2 * pi, 0, 10), "\n")                               // expect: 2*pi = 6.2831853072
#if (on & !off) #debug "on and not off\n" #end                                  // expect: on and not off
