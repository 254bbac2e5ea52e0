/* kernel_queue.h — items 0 .. count-1 handed to whichever worker asks next
 * (a busy core then holds up a build less than a fixed split would).  Only
 * for work whose arithmetic per item does not depend on the worker that
 * does it: results stay bit-identical for any thread count and timing. */
#ifndef WR_KERNEL_QUEUE_H
#define WR_KERNEL_QUEUE_H

#include <pthread.h>

typedef struct wr__queue {
    pthread_mutex_t lock;
    int next, count, locked; /* locked: the mutex exists */
} wr__queue;

/* Returns the workers to use: `threads`, or 1 when no mutex could be made. */
int wr__queue_init(wr__queue *q, int count, int threads);
/* The next item, or -1 when none is left. */
int wr__queue_next(wr__queue *q);
void wr__queue_destroy(wr__queue *q);

#endif
