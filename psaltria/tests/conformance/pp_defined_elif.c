// pp_defined_elif: defined / defined(), nested #if, #elif chains, #ifndef (expected values verified against gcc, LP64)
// expect: 113
#define HAVE_A
#define LEVEL 3
#if defined HAVE_A && defined(LEVEL) && !defined(HAVE_B)
#  if LEVEL == 1
int v = 1;
#  elif LEVEL == 2
int v = 2;
#  elif LEVEL == 3
#    ifdef HAVE_B
int v = 30;
#    else
int v = 3;
#    endif
#  else
int v = 4;
#  endif
#else
int v = 5;
#endif
#ifndef HAVE_B
#define HAVE_B 1
#endif
#if HAVE_B
int w = 10;
#endif
#if 0
#if garbage ((( here
#endif
int w2 = 1000;
#elif 1
int w2 = 100;
#endif
int main() { return v + w + w2; }
