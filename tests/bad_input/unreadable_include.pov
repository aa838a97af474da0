#include "unreadable.inc"
