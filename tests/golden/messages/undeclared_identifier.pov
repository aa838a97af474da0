#version 3.7;
// Using an identifier that was never declared is an error at the identifier.
#declare Known = 1;
#debug "parsed so far\n"                   // expect: parsed so far
#declare Sum = Known + Unknown_Thing * 2;  // expect error: 5:24 undeclared
