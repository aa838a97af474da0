#version 3.7;
// #warning goes to the warning stream, never to the #debug output.
#debug "before\n"                          // expect: before
#warning "this is a warning\n"
#warning concat("computed ", str(1 + 1, 0, 0), "\n")
#debug "after\n"                           // expect: after
