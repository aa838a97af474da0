#version 3.7;
// The version identifier follows #version, which takes any float expression; a #local copy allows
// an include file to restore it.
#debug concat("version ", str(version, 0, 2), "\n")     // expect: version 3.70
#declare Saved = version;
#version 3.5;
#debug concat("version ", str(version, 0, 2), "\n")     // expect: version 3.50
#version Saved + 0;
#debug concat("version ", str(version, 0, 2), "\n")     // expect: version 3.70
#if (version >= 3.7) #debug "3.7 features on\n" #end    // expect: 3.7 features on
