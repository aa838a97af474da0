#version 3.7;
// #error stops parsing with an error at the directive; #debug text printed before it is kept.
#debug "before the error\n"                // expect: before the error
#declare Reason = "bad setup";
#if (1)
  #error concat("stopped: ", Reason)       // expect error: 6:3 bad setup
#end
#debug "never printed\n"
