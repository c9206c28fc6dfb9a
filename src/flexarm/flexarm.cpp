// The one source of libflexarm.so itself (its code is the concerns' libraries, linked whole): it
// checks that the public header compiles on its own.
#include "flexarm/flexarm.hpp"
