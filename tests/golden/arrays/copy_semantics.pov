#version 3.7;
// Declaring an identifier from an array copies the array: changing the copy leaves the original.
#declare A = array[3] {1, 2, 3}
#declare B = A;
#declare B[0] = 100;
#debug concat("A[0]=", str(A[0], 0, 0), " B[0]=", str(B[0], 0, 0), "\n")     // expect: A[0]=1 B[0]=100
#macro SetFirst(Arr) #declare Arr[0] = -1; #end
SetFirst(A)
#debug concat("after SetFirst(A): A[0]=", str(A[0], 0, 0), "\n")             // expect: after SetFirst(A): A[0]=-1
