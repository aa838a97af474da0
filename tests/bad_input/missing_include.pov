#include "no_such_file_anywhere.inc"
sphere { <0, 0, 0>, 1 }
