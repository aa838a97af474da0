#version 3.7;
// A rainbow's up vector may not lie along its direction (checked once the block is closed).
rainbow { angle 42 width 5 direction <0, 0, 2> up -z }   // expect error: 3:54 co-linear
