/* string.h -- psaltria built-in header: these functions are VM intrinsics. */
#ifndef _PSALTRIA_STRING_H
#define _PSALTRIA_STRING_H
#ifndef NULL
#define NULL ((void*)0)
#endif
typedef unsigned long size_t;
unsigned long strlen(const char *s);
int strcmp(const char *a, const char *b);
int strncmp(const char *a, const char *b, unsigned long n);
char *strcpy(char *d, const char *s);
char *strncpy(char *d, const char *s, unsigned long n);
char *strcat(char *d, const char *s);
void *memset(void *d, int c, unsigned long n);
void *memcpy(void *d, const void *s, unsigned long n);
void *memmove(void *d, const void *s, unsigned long n);
int memcmp(const void *a, const void *b, unsigned long n);
char *strchr(const char *s, int c);
char *strrchr(const char *s, int c);
char *strpbrk(const char *s, const char *accept);
unsigned long strspn(const char *s, const char *accept);
unsigned long strcspn(const char *s, const char *reject);
char *strstr(const char *haystack, const char *needle);
char *strncat(char *d, const char *s, unsigned long n);
void *memchr(const void *s, int c, unsigned long n);
int strcoll(const char *a, const char *b);

/* strtok keeps its position between calls, in this program's own memory. */
static char *psaltria_strtok_next_;
static char *strtok(char *s, const char *delim)
{
    char *start;
    if (s == NULL)
        s = psaltria_strtok_next_;
    if (s == NULL)
        return NULL;
    s += strspn(s, delim);
    if (*s == '\0')
    {
        psaltria_strtok_next_ = NULL;
        return NULL;
    }
    start = s;
    s += strcspn(s, delim);
    if (*s == '\0')
        psaltria_strtok_next_ = NULL;
    else
    {
        *s = '\0';
        psaltria_strtok_next_ = s + 1;
    }
    return start;
}
#endif
