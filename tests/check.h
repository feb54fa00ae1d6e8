/* Minimal test harness: one line per check, and the closing "N passed, M failed" line CI reads. */
#ifndef COL_CHECK_H
#define COL_CHECK_H
#include <stdio.h>

static int check_pass_, check_fail_;

#define CHECK(cond, ...)                                                                           \
    do {                                                                                           \
        if (cond) {                                                                                \
            check_pass_++;                                                                         \
            printf("ok - ");                                                                       \
        } else {                                                                                   \
            check_fail_++;                                                                         \
            printf("not ok - %s:%d: ", __FILE__, __LINE__);                                        \
        }                                                                                          \
        printf(__VA_ARGS__);                                                                       \
        printf("\n");                                                                              \
    } while (0)

static inline int check_done(void)
{
    printf("%d passed, %d failed\n", check_pass_, check_fail_);
    return check_fail_ ? 1 : 0;
}
#endif
