// Copying the same-named fields between look-alike types: a core struct and the generated message
// that carries it (the core never includes generated headers). Each pair of types names its shared
// fields once, as an X-macro list beside the core struct, e.g.
//   #define BAXTER_PIVOTING_ATTEMPT_FIELDS(X) X(attempt) X(start_angle) ...
// and copies them with
//   BAXTER_PIVOTING_ATTEMPT_FIELDS(BAXTER_PIVOTING_COPY_FIELD)
// inside a function whose parameters are named `from` and `to`. A field missing on either side is
// a compile error, so a field added to the message and the list cannot be silently dropped.
#pragma once

#define BAXTER_PIVOTING_COPY_FIELD(field) to.field = from.field;
