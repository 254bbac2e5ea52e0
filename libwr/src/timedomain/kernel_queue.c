/* kernel_queue.c — the shared work queue of the kernel builders
#define _POSIX_C_SOURCE 200809L
 * (kernel_queue.h). */
#include "timedomain/kernel_queue.h"

int wr__queue_init(wr__queue *q, int count, int threads)
{
    q->next = 0;
    q->count = count;
    q->locked = threads > 1 && pthread_mutex_init(&q->lock, NULL) == 0;
    return q->locked ? threads : 1;
}

int wr__queue_next(wr__queue *q)
{
    int i;
    if (q->locked)
        pthread_mutex_lock(&q->lock);
    i = q->next < q->count ? q->next++ : -1;
    if (q->locked)
        pthread_mutex_unlock(&q->lock);
    return i;
}

void wr__queue_destroy(wr__queue *q)
{
    if (q->locked)
        pthread_mutex_destroy(&q->lock);
    q->locked = 0;
}
