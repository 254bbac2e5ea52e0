/* train.h — private entries of the N-wheel stepper (train.c) for its
 * single-wheel front end (contact.c). */
#ifndef WR_TRAIN_PRIVATE_H
#define WR_TRAIN_PRIVATE_H

#include "common/wr_common.h"

/* Set the near-critical flag from a critical speed v_cr (m/s, 0: unknown)
 * and the speed V: a set from tables does not know its track's v_cr. */
void wr__train_set_info(wr_train *t, double v_cr, double V);

/* For the tests: the history cycle of blk visits per phase (train_history.c,
 * "history sums"; 1: the plain sum), set before the first step.  Returns
 * the previous blk, or -1 with nothing changed (blk outside [1, 16], steps
 * already taken, or no memory). */
int wr__train_history_blocks(wr_train *t, int blk);

/* For the tests: the single wheel's paired sums (train_history.c, "Paired
 * sums"): mode 2 AVX2, 1 plain C, 0 off, set before the first step.
 * Returns the previous mode (a new stepper's: 2 where the CPU has AVX2 and
 * the pairs serve, else 0), or -1 with nothing changed (steps taken, mode
 * 2 without AVX2, or a stepper the pairs do not serve: several wheels or a
 * reduced-precision row). */
int wr__train_history_paired(wr_train *t, int mode);

#endif
