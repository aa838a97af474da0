#version 3.7;
// A plane's distance is measured along its normal made unit length, however long the normal is written.
#macro Hit(Name, O, From, Dir)
  #local N = <0, 0, 0>;
  #local H = trace(O, From, Dir, N);
  #debug concat(Name, " ", vstr(3, H, ",", 0, 4), " ", vstr(3, N, ",", 0, 4), "\n")
#end
Hit("long normal", plane { <0, 2, 0>, 1 }, <0, 10, 0>, -y)   // expect: long normal 0.0000,1.0000,0.0000 0.0000,1.0000,0.0000
Hit("slanted", plane { <-1, 0, 2>, 0.4 }, <0, 0, -10>, z)   // expect: slanted 0.0000,0.0000,0.4472 -0.4472,0.0000,0.8944
Hit("unit", plane { z, 0.2 }, <0, 0, -10>, z)   // expect: unit 0.0000,0.0000,0.2000 0.0000,0.0000,1.0000
#declare Tall = plane { <0, 3, 0>, 2 }
#if (inside(Tall, <0, 1.5, 0>))
  #debug "below\n"   // expect: below
#end
