/* stdbool.h -- bool, true and false are built in; this header exists for portability. */
#ifndef _PSALTRIA_STDBOOL_H
#define _PSALTRIA_STDBOOL_H
#endif
