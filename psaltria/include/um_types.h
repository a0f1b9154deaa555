/* um_types.h -- Ultraport base types for Carmina C. */
#ifndef _UM_TYPES_H
#define _UM_TYPES_H
typedef void UM_void;
typedef bool UM_bool;
typedef signed char UM_s8;
typedef unsigned char UM_u8;
typedef short UM_s16;
typedef unsigned short UM_u16;
typedef int UM_int;
typedef unsigned int UM_uint;
typedef int UM_s32;
typedef unsigned int UM_u32;
typedef float UM_f32;
typedef double UM_f64;
#define UM_TRUE 1
#define UM_FALSE 0
#endif
