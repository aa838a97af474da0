#version 3.7;
// Without #break, a true #case falls through: parsing goes on into the following clauses.
#macro Test(V)
  #debug concat("value ", str(V, 0, 0), ":")
  #switch (V)
    #case (1)
      #debug " one"
    #case (2)
      #debug " two"
    #break
    #case (3)
      #debug " three"
    #range (10, 20)
      #debug " ten-to-twenty"
    #else
      #debug " else"
  #end
  #debug "\n"
#end
Test(1)           // expect: value 1: one two
Test(2)           // expect: value 2: two
Test(3)           // expect: value 3: three ten-to-twenty else
Test(15)          // expect: value 15: ten-to-twenty else
Test(99)          // expect: value 99: else
// #break anywhere inside a case (3.7) leaves the #switch at once.
#switch (1)
  #case (1)
    #debug "before break\n"          // expect: before break
    #if (1)
      #break
    #end
    #debug "after break\n"
  #case (2)
    #debug "case 2\n"
#end
#debug "after switch\n"              // expect: after switch
