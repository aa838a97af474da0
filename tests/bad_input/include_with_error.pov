#include "has_error.inc"
sphere { <0, 0, 0>, 1 }
