#version 3.7;
// A macro whose value is chosen by #if: inside parentheses, a vector or a pigment, the #else and
// #end after the chosen value close the conditional on the way to the operator that follows the
// call (arrays.inc's Rand_Array_Item). At the top level of a #declare, POV-Ray stops there instead.
#macro Pick(A, B, C)
  #if (C)
    A
  #else
    B
  #end
#end
#declare V = (Pick(2, 3, 1) * 10);
#debug concat("first ", str(V, 0, 0), "\n")   // expect: first 20
#declare W = <Pick(2, 3, 0) * 10, 1, 2>;
#debug concat("second ", vstr(3, W, ",", 0, 0), "\n")   // expect: second 30,1,2
#declare Colors = array[2] { rgb <1, 0.5, 0.25>, rgb 1 }
#declare P = pigment { Pick(Colors[0], Colors[1], 1) * 0.5 }
#declare Q = pigment { Colors[0] * 2 }
#declare S = sphere { 0, Pick(1, 2, 0) * 3 }
#debug concat("sphere ", vstr(3, max_extent(S), ",", 0, 0), "\n")   // expect: sphere 6,6,6
