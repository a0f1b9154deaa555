/* setjmp.h -- psaltria built-in header. A jmp_buf holds a token naming a jump point the VM keeps
 * (the caller's frame, the instruction after the setjmp): longjmp returns there when that function
 * is still running, and traps otherwise (a jmp_buf never set, or set by a function that has
 * returned), whatever the buffer holds. Locals keep their latest values across a longjmp. */
#ifndef _PSALTRIA_SETJMP_H
#define _PSALTRIA_SETJMP_H
typedef long jmp_buf[2];
int setjmp(jmp_buf env);
void longjmp(jmp_buf env, int val);
#endif
