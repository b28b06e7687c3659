/* definite.c: see definite.h. */
#include "definite.h"

#include "model_limits.h"
#include "small_la.h"

int ws_definite_fails(double *A, int n)
{
    int row;
    return ws_la_ldl_decomp(A, n, WS_MODEL_PIVOT_TOL, &row) ? row : -1;
}
