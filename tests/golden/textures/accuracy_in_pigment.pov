#version 3.7;
// accuracy is a normal's: a pigment does not take it.
#declare P = pigment { bozo accuracy 0.1 }  // expect error: 3:29 accuracy
