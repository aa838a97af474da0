#version 3.7;
// A 1-d array: elements are assigned one by one with #declare A[I] = ..., indexed from 0.
#declare A = array[5];
#for (I, 0, 4)
  #declare A[I] = I * I;
#end
#declare Line = "";
#for (I, 0, 4)
  #declare Line = concat(Line, " ", str(A[I], 0, 0));
#end
#debug concat("squares:", Line, "\n")                                      // expect: squares: 0 1 4 9 16
#debug concat("size ", str(dimension_size(A, 1), 0, 0), ", dimensions ", str(dimensions(A), 0, 0), "\n")   // expect: size 5, dimensions 1
#declare A[2] = A[2] + 100;
#debug concat("A[2]=", str(A[2], 0, 0), " A[1+1]=", str(A[1 + 1], 0, 0), " A[2.9]=", str(A[2.9], 0, 0), "\n")   // expect: A[2]=104 A[1+1]=104 A[2.9]=104
#declare Size = array[2.7];
#debug concat("array[2.7] has ", str(dimension_size(Size, 1), 0, 0), " elements\n")  // expect: array[2.7] has 2 elements
