/*
 * This is a RANDOMLY GENERATED PROGRAM.
 *
 * Generator: csmith 2.3.0
 * Git version: 30dccd7
 * Options:   --seed 5 --no-packed-struct -o psaltria/tests/csmith/seed5.c
 * Seed:      5
 */

#include "csmith.h"


static long __undefined;

/* --- Struct/Union Declarations --- */
struct S0 {
   int8_t  f0;
   uint8_t  f1;
};

struct S1 {
   int8_t  f0;
   const uint16_t  f1;
   const volatile int8_t  f2;
   const volatile uint16_t  f3;
   int8_t  f4;
   volatile int64_t  f5;
   uint32_t  f6;
   volatile uint16_t  f7;
   const volatile int32_t  f8;
};

/* --- GLOBAL VARIABLES --- */
static volatile int32_t g_3 = 9L;/* VOLATILE GLOBAL g_3 */
static int32_t g_4 = 1L;
static int16_t g_12 = 0L;
static int16_t g_33 = 0x9080L;
static struct S0 g_34 = {0x91L,0x17L};
static uint64_t g_41 = 0x7655505F459CADFDLL;
static int32_t g_48 = 0x36453D1DL;
static int32_t * volatile g_47 = &g_48;/* VOLATILE GLOBAL g_47 */
static int64_t g_92 = (-1L);
static uint8_t *g_104 = (void*)0;
static struct S0 g_106 = {0x19L,0xA3L};
static volatile int64_t g_124 = 0L;/* VOLATILE GLOBAL g_124 */
static volatile int64_t * const g_123[10][2] = {{&g_124,&g_124},{&g_124,&g_124},{&g_124,&g_124},{&g_124,&g_124},{&g_124,&g_124},{&g_124,&g_124},{&g_124,&g_124},{&g_124,&g_124},{&g_124,&g_124},{&g_124,&g_124}};
static int16_t g_133 = 0L;
static int16_t g_134 = 1L;
static struct S0 *g_137 = (void*)0;
static struct S0 ** const  volatile g_136[5][4] = {{&g_137,&g_137,&g_137,&g_137},{&g_137,&g_137,&g_137,&g_137},{&g_137,&g_137,&g_137,&g_137},{&g_137,&g_137,&g_137,&g_137},{&g_137,&g_137,&g_137,&g_137}};
static struct S0 ** volatile g_156 = (void*)0;/* VOLATILE GLOBAL g_156 */
static struct S0 *g_158 = &g_106;
static struct S0 ** volatile g_157 = &g_158;/* VOLATILE GLOBAL g_157 */
static uint32_t g_164 = 1UL;
static uint32_t g_166 = 0x71F3EC1DL;
static volatile struct S1 g_180 = {0x0EL,0UL,2L,0x1540L,0x5CL,0x1FFD37754C0D22BELL,0xE263D67EL,0x42B9L,1L};/* VOLATILE GLOBAL g_180 */
static uint8_t g_194 = 0x62L;
static int32_t g_196 = 0xEB9ED40CL;
static struct S1 g_216 = {5L,0UL,0L,65535UL,0x52L,-10L,18446744073709551615UL,65534UL,-5L};/* VOLATILE GLOBAL g_216 */
static int8_t *g_225 = &g_34.f0;
static uint16_t g_227[9][10][2] = {{{9UL,65535UL},{65535UL,0UL},{0UL,0x3A7FL},{0UL,0UL},{0xFF7EL,65535UL},{1UL,0UL},{0xF6E7L,3UL},{65533UL,65532UL},{65535UL,0UL},{0x0C39L,0UL}},{{65535UL,65532UL},{65533UL,3UL},{0xF6E7L,0UL},{1UL,65535UL},{0xFF7EL,0UL},{0UL,65534UL},{65533UL,0x3CC3L},{0x647FL,0xCB10L},{65535UL,0x3A7FL},{65532UL,0UL}},{{7UL,0x7216L},{65535UL,3UL},{0x6328L,0x6328L},{0x8505L,65533UL},{0x3A7FL,65535UL},{0x73B9L,0x0C39L},{3UL,0x73B9L},{65533UL,65535UL},{65533UL,0x73B9L},{3UL,0x0C39L}},{{0x73B9L,65535UL},{0x3A7FL,65533UL},{0x8505L,0x6328L},{0x6328L,3UL},{65535UL,0x7216L},{7UL,0UL},{65532UL,0x3A7FL},{65535UL,0xCB10L},{0x647FL,0x3CC3L},{65533UL,65534UL}},{{0UL,0UL},{0xFF7EL,65535UL},{1UL,0UL},{0xF6E7L,3UL},{65533UL,65532UL},{65535UL,0UL},{0x0C39L,0UL},{65535UL,65532UL},{65533UL,3UL},{0xF6E7L,0UL}},{{1UL,65535UL},{0xFF7EL,0UL},{0UL,65534UL},{65533UL,0x3CC3L},{0x647FL,0xCB10L},{65535UL,0x3A7FL},{65532UL,0UL},{7UL,0x7216L},{65535UL,3UL},{0x6328L,0x6328L}},{{0x8505L,65533UL},{0x3A7FL,65535UL},{0x73B9L,0x0C39L},{3UL,0x73B9L},{65533UL,65535UL},{65533UL,0x73B9L},{3UL,0x0C39L},{0x73B9L,65535UL},{0x3A7FL,65533UL},{0x8505L,0x6328L}},{{0x6328L,3UL},{65535UL,0x7216L},{7UL,0UL},{65532UL,0x3A7FL},{65535UL,0xCB10L},{0x647FL,0x3CC3L},{65533UL,65534UL},{0UL,0UL},{0xFF7EL,65535UL},{1UL,0UL}},{{0xF6E7L,3UL},{65533UL,65532UL},{65535UL,0UL},{0x0C39L,0UL},{65535UL,65532UL},{65533UL,3UL},{0xF6E7L,0UL},{1UL,65535UL},{0xFF7EL,0UL},{0UL,65534UL}}};
static int32_t g_229 = 0x84CA3280L;
static uint8_t *g_241 = &g_34.f1;
static int16_t g_291 = 0x6898L;
static uint64_t g_295 = 18446744073709551614UL;
static volatile struct S1 g_332 = {0x64L,0UL,3L,0xC2F6L,0x36L,0x502C5DCA2D12A1F4LL,0xBF8910EDL,0UL,0x09306EC7L};/* VOLATILE GLOBAL g_332 */
static int8_t ****g_355 = (void*)0;
static struct S1 g_391 = {7L,0x4765L,0xE1L,1UL,0x4EL,-6L,0x1A19C31AL,0x5054L,0x9F74054FL};/* VOLATILE GLOBAL g_391 */
static int32_t * volatile g_411 = (void*)0;/* VOLATILE GLOBAL g_411 */
static int32_t * volatile g_412 = &g_196;/* VOLATILE GLOBAL g_412 */
static volatile uint64_t g_424 = 1UL;/* VOLATILE GLOBAL g_424 */
static int32_t * volatile g_445 = (void*)0;/* VOLATILE GLOBAL g_445 */
static uint32_t g_487 = 0x1186C667L;
static volatile uint32_t g_522 = 0x94DF5AC9L;/* VOLATILE GLOBAL g_522 */
static volatile int32_t *g_599[6][10][3] = {{{&g_3,(void*)0,&g_3},{&g_3,&g_3,&g_3},{&g_3,&g_3,&g_3},{(void*)0,&g_3,(void*)0},{&g_3,(void*)0,&g_3},{&g_3,&g_3,&g_3},{&g_3,(void*)0,&g_3},{(void*)0,&g_3,&g_3},{&g_3,&g_3,(void*)0},{&g_3,&g_3,&g_3}},{{(void*)0,&g_3,&g_3},{&g_3,&g_3,&g_3},{&g_3,&g_3,&g_3},{(void*)0,&g_3,&g_3},{&g_3,&g_3,&g_3},{&g_3,&g_3,(void*)0},{(void*)0,&g_3,&g_3},{&g_3,(void*)0,(void*)0},{&g_3,&g_3,&g_3},{(void*)0,(void*)0,&g_3}},{{&g_3,&g_3,&g_3},{&g_3,&g_3,&g_3},{&g_3,(void*)0,&g_3},{&g_3,&g_3,&g_3},{&g_3,&g_3,&g_3},{&g_3,(void*)0,&g_3},{&g_3,&g_3,&g_3},{(void*)0,(void*)0,&g_3},{&g_3,&g_3,&g_3},{&g_3,&g_3,(void*)0}},{{&g_3,&g_3,&g_3},{&g_3,&g_3,(void*)0},{&g_3,(void*)0,&g_3},{(void*)0,&g_3,&g_3},{&g_3,&g_3,&g_3},{&g_3,&g_3,&g_3},{&g_3,(void*)0,&g_3},{&g_3,&g_3,&g_3},{&g_3,(void*)0,(void*)0},{&g_3,&g_3,&g_3}},{{&g_3,&g_3,&g_3},{&g_3,&g_3,&g_3},{&g_3,(void*)0,&g_3},{&g_3,&g_3,(void*)0},{&g_3,&g_3,&g_3},{&g_3,&g_3,(void*)0},{&g_3,&g_3,&g_3},{&g_3,(void*)0,&g_3},{&g_3,&g_3,&g_3},{(void*)0,(void*)0,(void*)0}},{{&g_3,&g_3,&g_3},{&g_3,&g_3,&g_3},{&g_3,(void*)0,&g_3},{(void*)0,&g_3,(void*)0},{&g_3,&g_3,&g_3},{&g_3,(void*)0,&g_3},{&g_3,&g_3,&g_3},{&g_3,(void*)0,&g_3},{&g_3,&g_3,&g_3},{&g_3,&g_3,&g_3}}};
static volatile int32_t ** volatile g_598 = &g_599[3][4][1];/* VOLATILE GLOBAL g_598 */
static volatile struct S1 g_605 = {-3L,0x332AL,-4L,5UL,-10L,0x9A3BEB30949766D9LL,18446744073709551607UL,0xE091L,4L};/* VOLATILE GLOBAL g_605 */
static volatile struct S1 g_606 = {1L,1UL,0L,0xC74DL,4L,0x72DF971F1D62DBE0LL,0UL,0x2797L,0xFE45AD9BL};/* VOLATILE GLOBAL g_606 */
static int64_t *g_612 = &g_92;
static int64_t **g_611[3] = {&g_612,&g_612,&g_612};
static struct S0 **g_651 = &g_158;
static uint32_t g_662 = 4294967292UL;
static int64_t * volatile * volatile g_679 = &g_612;/* VOLATILE GLOBAL g_679 */
static struct S1 g_728 = {0x76L,0xEF07L,0xE8L,0UL,0x03L,-4L,0UL,0x6834L,0L};/* VOLATILE GLOBAL g_728 */
static int32_t *g_734[2][7] = {{(void*)0,&g_48,&g_196,&g_196,&g_196,&g_48,(void*)0},{(void*)0,&g_48,&g_196,&g_196,&g_196,&g_48,(void*)0}};
static int32_t ** volatile g_763[9] = {&g_734[1][4],&g_734[1][4],&g_734[1][4],&g_734[1][4],&g_734[1][4],&g_734[1][4],&g_734[1][4],&g_734[1][4],&g_734[1][4]};
static int32_t ** volatile g_764 = &g_734[0][6];/* VOLATILE GLOBAL g_764 */
static int32_t * volatile g_769 = &g_196;/* VOLATILE GLOBAL g_769 */
static int16_t g_817 = 1L;
static int32_t * volatile g_820 = (void*)0;/* VOLATILE GLOBAL g_820 */
static int32_t * volatile g_821 = &g_229;/* VOLATILE GLOBAL g_821 */
static struct S1 g_847[10] = {{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L},{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L},{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L},{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L},{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L},{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L},{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L},{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L},{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L},{-9L,0x9A5FL,0L,8UL,0x74L,6L,0x46B2971EL,65535UL,0L}};
static struct S1 g_849 = {-8L,65528UL,3L,0x3022L,0x2BL,0xA532F9CB817017F7LL,4UL,0xC904L,1L};/* VOLATILE GLOBAL g_849 */
static volatile int64_t g_856 = 0L;/* VOLATILE GLOBAL g_856 */
static volatile int16_t g_900 = (-1L);/* VOLATILE GLOBAL g_900 */
static volatile uint64_t g_901 = 18446744073709551615UL;/* VOLATILE GLOBAL g_901 */
static int32_t ** volatile g_906 = &g_734[1][1];/* VOLATILE GLOBAL g_906 */
static int32_t g_925[10][10] = {{0L,0xEEDCD5AFL,0xF1D85553L,1L,(-6L),0L,(-6L),1L,0xF1D85553L,0xEEDCD5AFL},{0xA19660D2L,(-1L),(-1L),0x65EE2D3FL,0x53C6B74CL,1L,(-1L),0xF1D85553L,0x2070D468L,0x2070D468L},{(-1L),0xF28E672DL,1L,0L,0L,1L,0xF28E672DL,(-1L),0x65EE2D3FL,(-1L)},{0xA19660D2L,(-1L),1L,(-1L),1L,0L,0L,(-1L),0L,0L},{0L,1L,1L,1L,0L,(-1L),0x65EE2D3FL,(-1L),0xF28E672DL,1L},{0x65EE2D3FL,0x53C6B74CL,1L,(-1L),0xF1D85553L,0x2070D468L,0x2070D468L,0xF1D85553L,(-1L),1L},{(-1L),(-1L),(-1L),1L,0L,0xEEDCD5AFL,0xF1D85553L,1L,(-6L),0L},{1L,0L,0xF1D85553L,0xF28E672DL,1L,0xF28E672DL,0xF1D85553L,0L,1L,(-1L)},{0x53C6B74CL,(-1L),(-6L),0L,0L,0xA19660D2L,0x2070D468L,1L,1L,0x2070D468L},{0L,0x53C6B74CL,0L,0L,0x53C6B74CL,0L,0x65EE2D3FL,0xA19660D2L,1L,0xEEDCD5AFL}};
static volatile struct S1 *g_997 = &g_332;
static volatile struct S1 ** const g_996 = &g_997;
static struct S1 *g_999 = &g_847[2];
static struct S1 **g_998[8] = {(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0};
static uint32_t * volatile *g_1018 = (void*)0;
static int32_t * volatile g_1019 = &g_48;/* VOLATILE GLOBAL g_1019 */
static uint8_t g_1076 = 255UL;
static uint32_t *g_1105 = &g_164;
static uint32_t **g_1104 = &g_1105;
static struct S1 g_1120 = {0xE7L,0x558EL,9L,0UL,-1L,0x8CD39313CD08A5FFLL,0xA4600E9DL,3UL,0xF1AF652DL};/* VOLATILE GLOBAL g_1120 */
static int32_t * volatile g_1191 = &g_48;/* VOLATILE GLOBAL g_1191 */
static int32_t * volatile g_1209 = &g_48;/* VOLATILE GLOBAL g_1209 */
static int64_t * const **g_1239 = (void*)0;
static int64_t * const ***g_1238 = &g_1239;
static int64_t * const ***g_1243 = &g_1239;
static struct S1 g_1257[4][2][3] = {{{{0xC1L,0xAFCEL,1L,5UL,0xEFL,0x0D7AC49C9B81B4CFLL,18446744073709551611UL,0x2D96L,0x16E76447L},{9L,0UL,0xDAL,0UL,0x0CL,0x625A847D351D6C23LL,0UL,0x8779L,0xA23B68ECL},{0L,0xE6FDL,1L,6UL,1L,-1L,0xAE092898L,65535UL,-2L}},{{9L,0UL,0xDAL,0UL,0x0CL,0x625A847D351D6C23LL,0UL,0x8779L,0xA23B68ECL},{0xC1L,0xAFCEL,1L,5UL,0xEFL,0x0D7AC49C9B81B4CFLL,18446744073709551611UL,0x2D96L,0x16E76447L},{0L,0xE6FDL,1L,6UL,1L,-1L,0xAE092898L,65535UL,-2L}}},{{{0x31L,65535UL,0xE3L,1UL,0x9EL,0L,4UL,65535UL,1L},{0x31L,65535UL,0xE3L,1UL,0x9EL,0L,4UL,65535UL,1L},{0L,0xE6FDL,1L,6UL,1L,-1L,0xAE092898L,65535UL,-2L}},{{0xC1L,0xAFCEL,1L,5UL,0xEFL,0x0D7AC49C9B81B4CFLL,18446744073709551611UL,0x2D96L,0x16E76447L},{9L,0UL,0xDAL,0UL,0x0CL,0x625A847D351D6C23LL,0UL,0x8779L,0xA23B68ECL},{0L,0xE6FDL,1L,6UL,1L,-1L,0xAE092898L,65535UL,-2L}}},{{{9L,0UL,0xDAL,0UL,0x0CL,0x625A847D351D6C23LL,0UL,0x8779L,0xA23B68ECL},{0xC1L,0xAFCEL,1L,5UL,0xEFL,0x0D7AC49C9B81B4CFLL,18446744073709551611UL,0x2D96L,0x16E76447L},{0L,0xE6FDL,1L,6UL,1L,-1L,0xAE092898L,65535UL,-2L}},{{0x31L,65535UL,0xE3L,1UL,0x9EL,0L,4UL,65535UL,1L},{0x31L,65535UL,0xE3L,1UL,0x9EL,0L,4UL,65535UL,1L},{0L,0xE6FDL,1L,6UL,1L,-1L,0xAE092898L,65535UL,-2L}}},{{{0xC1L,0xAFCEL,1L,5UL,0xEFL,0x0D7AC49C9B81B4CFLL,18446744073709551611UL,0x2D96L,0x16E76447L},{9L,0UL,0xDAL,0UL,0x0CL,0x625A847D351D6C23LL,0UL,0x8779L,0xA23B68ECL},{0L,0xE6FDL,1L,6UL,1L,-1L,0xAE092898L,65535UL,-2L}},{{9L,0UL,0xDAL,0UL,0x0CL,0x625A847D351D6C23LL,0UL,0x8779L,0xA23B68ECL},{0xC1L,0xAFCEL,1L,5UL,0xEFL,0x0D7AC49C9B81B4CFLL,18446744073709551611UL,0x2D96L,0x16E76447L},{0L,0xE6FDL,1L,6UL,1L,-1L,0xAE092898L,65535UL,-2L}}}};
static struct S0 * volatile g_1259 = (void*)0;/* VOLATILE GLOBAL g_1259 */
static struct S0 * volatile g_1260[3][9] = {{(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0},{&g_34,&g_34,&g_34,&g_34,&g_34,&g_34,&g_34,&g_34,&g_34},{(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0,(void*)0}};
static volatile struct S1 g_1278 = {-1L,1UL,0x2AL,0UL,0L,0xB8481882D84B0D10LL,18446744073709551615UL,1UL,0xD082A4AAL};/* VOLATILE GLOBAL g_1278 */
static int32_t g_1289 = 0xC80611D2L;
static struct S1 *** volatile g_1403 = (void*)0;/* VOLATILE GLOBAL g_1403 */
static struct S1 *** volatile g_1404 = &g_998[3];/* VOLATILE GLOBAL g_1404 */
static int32_t ** const  volatile g_1422[8] = {&g_734[1][4],&g_734[1][4],&g_734[0][6],&g_734[1][4],&g_734[1][4],&g_734[0][6],&g_734[1][4],&g_734[1][4]};
static int32_t ** volatile g_1424 = &g_734[0][6];/* VOLATILE GLOBAL g_1424 */
static volatile uint16_t **g_1436 = (void*)0;
static const uint16_t *g_1441 = &g_216.f1;
static const uint16_t **g_1440 = &g_1441;
static uint8_t g_1481 = 1UL;
static struct S0 g_1536 = {4L,1UL};
static struct S1 g_1552 = {4L,0x7C42L,0xBDL,0x5BF0L,0x28L,0x9BEDAFDE80E83558LL,0xF764B6F1L,0UL,0x8F16B631L};/* VOLATILE GLOBAL g_1552 */
static int32_t ** volatile g_1564 = &g_734[0][6];/* VOLATILE GLOBAL g_1564 */
static volatile struct S1 g_1567[4][8][3] = {{{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}}},{{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}}},{{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}}},{{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}},{{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L},{0xEAL,0x602AL,1L,65531UL,1L,0xF788C24B4A8ECD6ELL,7UL,0UL,0x8117F7F5L}}}};
static struct S1 g_1598 = {-1L,0x347FL,-6L,8UL,-1L,0xFA9D4D407E844302LL,0UL,0x11E3L,0x3F811A1EL};/* VOLATILE GLOBAL g_1598 */
static volatile int8_t * volatile * const  volatile *g_1611 = (void*)0;
static volatile int8_t * volatile * const  volatile * volatile *g_1610 = &g_1611;
static volatile uint8_t g_1620[1] = {0x5AL};
static const volatile uint8_t *g_1619[8] = {&g_1620[0],&g_1620[0],&g_1620[0],&g_1620[0],&g_1620[0],&g_1620[0],&g_1620[0],&g_1620[0]};
static const volatile uint8_t **g_1618 = &g_1619[5];
static const volatile uint8_t ** volatile *g_1617 = &g_1618;
static uint16_t g_1631 = 0x1B74L;
static int32_t ** volatile g_1634 = &g_734[1][0];/* VOLATILE GLOBAL g_1634 */
static struct S1 g_1640 = {1L,65535UL,0x84L,0x40DBL,0L,0L,0x40C297E2L,0x0477L,0x6BFE3B4BL};/* VOLATILE GLOBAL g_1640 */
static volatile int16_t g_1672 = (-2L);/* VOLATILE GLOBAL g_1672 */
static int32_t *g_1677 = &g_48;
static int32_t * volatile g_1680[2] = {&g_48,&g_48};
static int32_t ** volatile g_1703 = &g_734[0][6];/* VOLATILE GLOBAL g_1703 */
static int32_t *g_1716 = (void*)0;
static int32_t **g_1715 = &g_1716;
static int32_t *** volatile g_1717[6][8][1] = {{{(void*)0},{&g_1715},{(void*)0},{(void*)0},{&g_1715},{(void*)0},{(void*)0},{&g_1715}},{{(void*)0},{(void*)0},{&g_1715},{(void*)0},{(void*)0},{&g_1715},{(void*)0},{(void*)0}},{{&g_1715},{(void*)0},{(void*)0},{&g_1715},{(void*)0},{(void*)0},{&g_1715},{(void*)0}},{{(void*)0},{&g_1715},{(void*)0},{(void*)0},{&g_1715},{(void*)0},{(void*)0},{&g_1715}},{{(void*)0},{(void*)0},{&g_1715},{(void*)0},{(void*)0},{&g_1715},{(void*)0},{(void*)0}},{{&g_1715},{(void*)0},{(void*)0},{&g_1715},{(void*)0},{(void*)0},{&g_1715},{(void*)0}}};
static volatile int32_t g_1727[7][4] = {{(-1L),(-1L),0x553F1CCCL,(-1L)},{1L,0x4E0E23B4L,0x4E0E23B4L,1L},{1L,0L,0x553F1CCCL,0x1DAB3223L},{(-1L),1L,1L,1L},{(-1L),1L,(-1L),1L},{1L,1L,(-1L),0x1DAB3223L},{0x553F1CCCL,0L,1L,1L}};
static volatile int32_t g_1728 = 0x699FDE71L;/* VOLATILE GLOBAL g_1728 */
static volatile int16_t * volatile g_1772 = &g_1672;/* VOLATILE GLOBAL g_1772 */
static volatile int16_t * volatile * volatile g_1771 = &g_1772;/* VOLATILE GLOBAL g_1771 */
static uint32_t g_1775 = 0xE1DAD4F5L;
static struct S0 g_1782 = {0x75L,0xDEL};
static int32_t ** volatile g_1804 = &g_1677;/* VOLATILE GLOBAL g_1804 */
static struct S1 g_1879 = {-1L,0x3EE4L,1L,0xAEB2L,-2L,0L,1UL,65535UL,0xAB5B7997L};/* VOLATILE GLOBAL g_1879 */
static int8_t **g_1904 = &g_225;
static int8_t ***g_1903[8] = {&g_1904,&g_1904,&g_1904,&g_1904,&g_1904,&g_1904,&g_1904,&g_1904};


/* --- FORWARD DECLARATIONS --- */
static int32_t  func_1(void);
static int32_t  func_5(uint16_t  p_6, uint64_t  p_7, int8_t  p_8);
static uint16_t  func_14(struct S0  p_15, int16_t * p_16, uint64_t  p_17);
static struct S0  func_18(int64_t  p_19, const int16_t * p_20, int32_t  p_21);
static int32_t  func_30(int16_t * const  p_31);
static uint32_t  func_55(const uint8_t * p_56, struct S0 * p_57);
static int8_t * func_73(int16_t  p_74, uint8_t * p_75, uint8_t * p_76);
static uint8_t  func_83(const int64_t  p_84);
static int32_t * func_85(const uint8_t  p_86, int8_t  p_87);
static uint16_t  func_94(int16_t  p_95, int8_t * p_96, int8_t  p_97, const struct S0 * p_98, int16_t  p_99);


/* --- FUNCTIONS --- */
/* ------------------------------------------ */
/* 
 * reads : g_4 g_1209 g_48
 * writes: g_4
 */
static int32_t  func_1(void)
{ /* block id: 0 */
    uint32_t l_2[1][8][1];
    int8_t l_9 = (-2L);
    int32_t l_13 = 0xA87FCE6BL;
    int32_t *l_1706 = &g_196;
    int64_t *l_1711 = (void*)0;
    int64_t *l_1714 = &g_92;
    int32_t l_1726 = 0x082DA5CEL;
    int32_t l_1733 = (-1L);
    int32_t l_1734 = (-4L);
    int32_t l_1736 = 2L;
    const uint32_t l_1846[5] = {0xEE0CB0B4L,0xEE0CB0B4L,0xEE0CB0B4L,0xEE0CB0B4L,0xEE0CB0B4L};
    int32_t l_1882 = 0L;
    int32_t l_1889 = (-1L);
    int32_t l_1891 = 0L;
    int32_t l_1893 = (-7L);
    int i, j, k;
    for (i = 0; i < 1; i++)
    {
        for (j = 0; j < 8; j++)
        {
            for (k = 0; k < 1; k++)
                l_2[i][j][k] = 4294967295UL;
        }
    }
    for (g_4 = 0; (g_4 >= 0); g_4 -= 1)
    { /* block id: 3 */
        int8_t l_10 = 0x4CL;
        int16_t *l_11[8] = {&g_12,&g_12,&g_12,&g_12,&g_12,&g_12,&g_12,&g_12};
        int32_t l_1678 = 0x3543B41DL;
        int32_t *l_1704 = &g_229;
        uint32_t l_1721 = 0UL;
        int64_t l_1731 = 0xA9D9802EE2257770LL;
        int32_t l_1732 = 0x64821F44L;
        int8_t l_1737 = 0xCEL;
        uint8_t l_1739 = 255UL;
        uint32_t l_1766 = 0xA6B83CD5L;
        int32_t l_1886 = 1L;
        int8_t ***l_1927 = &g_1904;
        int i;
    }
    return (*g_1209);
}


/* ------------------------------------------ */
/* 
 * reads : g_158 g_925 g_1076 g_612 g_92 g_817 g_1598.f4 g_1620 g_1105 g_164 g_1703
 * writes: g_106 g_925 g_817 g_734
 */
static int32_t  func_5(uint16_t  p_6, uint64_t  p_7, int8_t  p_8)
{ /* block id: 746 */
    struct S0 l_1679 = {0x88L,0UL};
    int32_t *l_1681 = &g_925[9][6];
    int8_t **l_1682 = (void*)0;
    int8_t ***l_1683 = (void*)0;
    int8_t **l_1685[7][2] = {{(void*)0,(void*)0},{(void*)0,(void*)0},{(void*)0,(void*)0},{&g_225,&g_225},{(void*)0,&g_225},{&g_225,(void*)0},{(void*)0,(void*)0}};
    int8_t ***l_1684 = &l_1685[5][0];
    int16_t *l_1700 = &g_134;
    int16_t **l_1699[7];
    int16_t ***l_1698 = &l_1699[3];
    int64_t l_1701 = (-5L);
    int32_t **l_1702 = &l_1681;
    int i, j;
    for (i = 0; i < 7; i++)
        l_1699[i] = &l_1700;
    (*g_158) = l_1679;
    (*l_1681) ^= p_6;
    (*g_1703) = ((*l_1702) = func_85(((((4L || ((l_1682 == ((*l_1684) = l_1682)) , (g_1076 , (safe_mul_func_uint16_t_u_u((safe_rshift_func_int16_t_s_s((g_817 ^= ((0x48AAAFA190CD8125LL & (safe_sub_func_uint32_t_u_u(0x1F7E6E7FL, 1L))) ^ (safe_div_func_int64_t_s_s((safe_mul_func_int8_t_s_s((((((safe_mod_func_uint8_t_u_u(((((l_1679 , (void*)0) != l_1698) != (*l_1681)) | 7L), 6UL)) < 0xBD744AA3A1C3E93BLL) < (*l_1681)) , p_7) && (*g_612)), p_6)), p_8)))), g_1598.f4)), g_1620[0]))))) >= p_8) ^ (*g_1105)) , 255UL), l_1701));
    return p_8;
}


/* ------------------------------------------ */
/* 
 * reads : g_999 g_847 g_227 g_225 g_1104 g_1105 g_164 g_612 g_92 g_1191 g_48 g_34.f0 g_332.f7 g_12 g_47 g_1209 g_1120.f5 g_849.f0 g_728.f0 g_216.f1 g_158 g_241 g_34.f1 g_1278 g_332.f5 g_194 g_1289 g_906 g_734 g_4 g_605.f8 g_817 g_133 g_332.f0 g_229 g_925 g_1019 g_606.f6 g_391.f0 g_996 g_997 g_332 g_679 g_1404 g_849.f4 g_1424 g_295 g_196 g_1436 g_412 g_1481 g_1441 g_1536 g_1552 g_391.f2 g_1257.f4 g_1564 g_1120.f4 g_216.f0 g_1567 g_1598 g_1120.f8 g_856 g_355 g_1610 g_41 g_1617 g_728.f6 g_1634 g_1640 g_1120.f0 g_662
 * writes: g_34.f0 g_1120.f4 g_295 g_92 g_48 g_849.f0 g_611 g_133 g_291 g_106 g_216.f4 g_164 g_227 g_734 g_34.f1 g_194 g_1120.f0 g_662 g_817 g_229 g_34 g_391.f0 g_998 g_849.f4 g_1076 g_1440 g_196 g_1481 g_1104 g_216.f0 g_355 g_41 g_1631 g_997 g_1677
 */
static uint16_t  func_14(struct S0  p_15, int16_t * p_16, uint64_t  p_17)
{ /* block id: 481 */
    uint8_t l_1181 = 0xA1L;
    int32_t l_1184 = 7L;
    uint8_t ***l_1192 = (void*)0;
    int64_t * const ***l_1241 = (void*)0;
    int32_t *l_1263 = &g_196;
    struct S0 *l_1318 = &g_34;
    int8_t l_1331 = 0x35L;
    int64_t *l_1333 = &g_92;
    int8_t l_1374 = 1L;
    int32_t l_1375[5] = {0x22FEF915L,0x22FEF915L,0x22FEF915L,0x22FEF915L,0x22FEF915L};
    struct S1 **l_1402 = &g_999;
    uint32_t l_1413 = 0UL;
    int16_t *l_1421 = &g_291;
    int32_t l_1455 = 0x883AA2A0L;
    int8_t **l_1520[7];
    uint32_t **l_1560 = &g_1105;
    uint8_t l_1563[6][6] = {{6UL,6UL,1UL,1UL,6UL,6UL},{6UL,1UL,1UL,6UL,6UL,1UL},{6UL,6UL,1UL,1UL,6UL,6UL},{6UL,1UL,1UL,6UL,6UL,1UL},{6UL,6UL,1UL,1UL,6UL,6UL},{6UL,1UL,1UL,6UL,6UL,1UL}};
    const int16_t *l_1577 = &g_133;
    const int16_t **l_1576 = &l_1577;
    int8_t *****l_1608 = (void*)0;
    int i, j;
    for (i = 0; i < 7; i++)
        l_1520[i] = &g_225;
    if ((safe_div_func_uint16_t_u_u(((safe_div_func_uint16_t_u_u(((*g_999) , (((*g_225) = ((0x3A1858B4305B5310LL <= 6UL) || g_227[6][7][0])) > p_15.f0)), l_1181)) <= ((!0xBC94L) , (-8L))), (p_15.f1 ^ p_17))))
    { /* block id: 483 */
        uint32_t l_1206 = 18446744073709551615UL;
        int32_t l_1207[4][3] = {{0x0489277DL,0x0489277DL,0xD08F316EL},{(-4L),(-4L),0xF63EE2C3L},{0x0489277DL,0x0489277DL,0xD08F316EL},{(-4L),(-4L),0xF63EE2C3L}};
        int8_t l_1208 = 0x4EL;
        struct S0 l_1258[1] = {{0xC3L,0xE1L}};
        int32_t l_1283 = 1L;
        const int64_t *l_1330 = &g_92;
        const int64_t **l_1329[9][5][2] = {{{&l_1330,&l_1330},{(void*)0,(void*)0},{&l_1330,&l_1330},{&l_1330,&l_1330},{&l_1330,(void*)0}},{{&l_1330,&l_1330},{&l_1330,&l_1330},{&l_1330,&l_1330},{&l_1330,(void*)0},{&l_1330,&l_1330}},{{&l_1330,&l_1330},{&l_1330,(void*)0},{(void*)0,&l_1330},{&l_1330,&l_1330},{&l_1330,&l_1330}},{{(void*)0,&l_1330},{&l_1330,&l_1330},{&l_1330,&l_1330},{&l_1330,&l_1330},{(void*)0,&l_1330}},{{&l_1330,&l_1330},{&l_1330,&l_1330},{(void*)0,(void*)0},{&l_1330,&l_1330},{&l_1330,&l_1330}},{{&l_1330,(void*)0},{&l_1330,&l_1330},{&l_1330,&l_1330},{&l_1330,&l_1330},{&l_1330,(void*)0}},{{&l_1330,&l_1330},{&l_1330,&l_1330},{&l_1330,(void*)0},{(void*)0,&l_1330},{&l_1330,&l_1330}},{{&l_1330,&l_1330},{(void*)0,&l_1330},{&l_1330,&l_1330},{&l_1330,&l_1330},{&l_1330,&l_1330}},{{(void*)0,&l_1330},{&l_1330,&l_1330},{&l_1330,&l_1330},{(void*)0,(void*)0},{&l_1330,&l_1330}}};
        int64_t ***l_1384[4];
        int64_t ****l_1383 = &l_1384[2];
        int32_t *l_1405 = &g_925[6][6];
        int i, j, k;
        for (i = 0; i < 4; i++)
            l_1384[i] = &g_611[1];
lbl_1408:
        l_1184 ^= (safe_unary_minus_func_uint32_t_u(l_1181));
        for (p_17 = 5; (p_17 != 13); p_17 = safe_add_func_uint8_t_u_u(p_17, 8))
        { /* block id: 487 */
            struct S0 l_1187 = {0x9FL,0UL};
            int32_t l_1228[6][8];
            uint32_t l_1285[3];
            int32_t *l_1302 = &l_1228[5][1];
            int64_t *l_1332 = &g_92;
            int32_t l_1361 = (-1L);
            int64_t l_1377 = 0xF2E2858F9D3F6FA5LL;
            int i, j;
            for (i = 0; i < 6; i++)
            {
                for (j = 0; j < 8; j++)
                    l_1228[i][j] = 0xD4322F40L;
            }
            for (i = 0; i < 3; i++)
                l_1285[i] = 0xDD0E5721L;
            for (g_1120.f4 = 0; (g_1120.f4 <= 2); g_1120.f4 += 1)
            { /* block id: 490 */
                uint64_t l_1190 = 0UL;
                uint64_t *l_1205[9];
                int16_t l_1255 = 0x3150L;
                int32_t l_1286 = (-1L);
                uint32_t l_1311 = 1UL;
                int i;
                for (i = 0; i < 9; i++)
                    l_1205[i] = &g_41;
                for (g_295 = 0; (g_295 <= 2); g_295 += 1)
                { /* block id: 493 */
                    l_1187 = p_15;
                    (*g_1191) &= (((*g_612) &= ((-1L) < ((9UL | (l_1184 &= (**g_1104))) == l_1190))) && ((*g_612) = p_17));
                }
                if ((0UL > (((((((((void*)0 == l_1192) ^ (safe_sub_func_int32_t_s_s(p_15.f1, (((*g_225) == (safe_rshift_func_int8_t_s_s(p_17, 1))) < (18446744073709551615UL && (p_17 | (safe_rshift_func_uint16_t_u_u(((((safe_lshift_func_int8_t_s_u(((safe_mod_func_int16_t_s_s((((safe_add_func_uint64_t_u_u((l_1206 &= p_15.f0), 18446744073709551613UL)) <= 0L) > p_15.f1), g_332.f7)) || l_1190), l_1207[0][2])) & l_1207[0][2]) ^ l_1207[3][0]) || 255UL), 6)))))))) & (-3L)) != p_15.f1) && g_12) & 0x6EDBFC4B68AAD0E5LL) > 0x0402C08E76E0538ALL) <= l_1208)))
                { /* block id: 501 */
                    int8_t *l_1218 = &g_849.f0;
                    int64_t ***l_1219 = &g_611[1];
                    int64_t **l_1221 = (void*)0;
                    int64_t ***l_1220 = &l_1221;
                    int16_t *l_1226 = &g_291;
                    int8_t *l_1227 = &l_1208;
                    (*g_1209) = (*g_47);
                    l_1228[5][1] = ((safe_rshift_func_int16_t_s_s((((safe_rshift_func_int8_t_s_s(((*l_1227) ^= ((((((safe_div_func_int8_t_s_s((*g_225), ((*g_1105) | (((safe_mod_func_int8_t_s_s(p_17, ((*l_1218) &= ((l_1187.f0 < g_1120.f5) , p_17)))) == (((*l_1219) = &g_612) == ((*l_1220) = &g_612))) != (safe_lshift_func_uint8_t_u_u((((*l_1226) = ((*p_16) = (safe_add_func_uint16_t_u_u((l_1184 && p_15.f0), 0UL)))) ^ g_728.f0), l_1181)))))) > 0x5412L) <= 1L) < 0x2DL) , 0x2D99D6635EA3839ELL) || 0xA166070E7B6DC76BLL)), l_1181)) < 0x03E853FA5AA14651LL) >= 0xD7BB226321F4D92ALL), g_216.f1)) , 0xABBB16A0L);
                }
                else
                { /* block id: 510 */
                    int64_t * const ****l_1240 = &g_1238;
                    int64_t * const ****l_1242 = (void*)0;
                    int32_t l_1256 = 0x9188172EL;
                    struct S0 *l_1261 = (void*)0;
                    struct S0 l_1262[9] = {{3L,0UL},{0xD4L,0xF6L},{3L,0UL},{0xD4L,0xF6L},{3L,0UL},{0xD4L,0xF6L},{3L,0UL},{0xD4L,0xF6L},{3L,0UL}};
                    int i;
                    l_1262[6] = (p_15 = ((*g_158) = l_1258[0]));
                    l_1263 = (void*)0;
                }
                for (g_216.f4 = 2; (g_216.f4 >= 0); g_216.f4 -= 1)
                { /* block id: 522 */
                    int32_t *l_1281 = (void*)0;
                    int32_t *l_1282[8][2][1];
                    uint16_t *l_1284 = &g_227[6][7][0];
                    uint32_t *l_1287[7][10][3] = {{{&l_1285[2],&l_1285[0],&l_1285[0]},{&g_662,&g_662,&g_166},{&g_662,&l_1285[0],(void*)0},{(void*)0,&l_1285[0],&g_166},{&g_662,&l_1285[0],(void*)0},{&l_1285[0],&l_1285[2],&g_166},{&g_662,&g_662,&l_1285[0]},{&g_166,&g_166,&g_662},{&g_166,&l_1285[1],&l_1285[0]},{&g_166,&g_662,&g_662}},{{&g_662,(void*)0,&l_1285[0]},{&g_662,&g_662,(void*)0},{&g_662,&l_1285[0],&g_662},{(void*)0,(void*)0,&l_1285[2]},{&g_662,&g_166,&l_1285[0]},{&l_1285[2],&g_166,&g_662},{&l_1285[1],&g_662,&l_1285[1]},{&g_166,&l_1285[0],&g_166},{&l_1285[0],&g_662,&g_166},{&l_1285[1],&l_1285[1],&l_1285[0]}},{{&g_166,&l_1285[0],(void*)0},{&l_1285[1],&g_166,(void*)0},{&l_1285[0],&l_1285[2],&g_662},{&g_166,&g_662,(void*)0},{&l_1285[1],&g_166,&l_1285[0]},{&l_1285[2],&g_662,&l_1285[0]},{&g_662,&l_1285[1],&l_1285[1]},{(void*)0,&l_1285[1],&g_662},{&g_662,&g_166,&g_662},{&g_662,&g_662,&g_662}},{{&g_662,&l_1285[0],&g_662},{&g_166,&g_662,&g_662},{(void*)0,&g_166,&g_166},{&l_1285[2],&l_1285[1],&l_1285[2]},{&l_1285[0],&l_1285[1],&l_1285[2]},{(void*)0,&g_662,&g_662},{&l_1285[1],&g_166,&l_1285[0]},{&g_662,&g_662,(void*)0},{&l_1285[0],&l_1285[2],&g_662},{&l_1285[1],&g_166,&g_662}},{{&g_166,&l_1285[0],&l_1285[0]},{(void*)0,&l_1285[1],&g_662},{(void*)0,&g_662,&g_662},{(void*)0,&l_1285[0],(void*)0},{&g_662,&g_662,&l_1285[0]},{&l_1285[0],&g_166,&g_662},{&l_1285[2],&g_166,&l_1285[2]},{&l_1285[2],(void*)0,&l_1285[2]},{&l_1285[0],&l_1285[0],&g_166},{&l_1285[0],&g_662,&g_662}},{{&l_1285[2],(void*)0,&g_662},{&g_166,&g_662,&g_662},{&l_1285[2],&g_662,&g_662},{&l_1285[0],&l_1285[2],&g_662},{&l_1285[0],&l_1285[0],&l_1285[1]},{&l_1285[2],&g_166,&l_1285[0]},{&l_1285[2],&g_166,&l_1285[0]},{&l_1285[0],(void*)0,(void*)0},{&g_662,&l_1285[2],&g_662},{(void*)0,&g_166,(void*)0}},{{(void*)0,&g_166,(void*)0},{(void*)0,&g_662,&l_1285[0]},{&g_166,&g_166,&g_166},{&l_1285[1],&g_166,&g_166},{&l_1285[0],&l_1285[2],&l_1285[1]},{&g_662,(void*)0,&g_662},{&l_1285[1],&g_166,&l_1285[0]},{(void*)0,&g_166,&l_1285[2]},{&l_1285[0],&l_1285[0],&g_662},{&l_1285[2],&l_1285[2],(void*)0}}};
                    int32_t l_1288[6];
                    int16_t *l_1291 = &g_12;
                    int16_t **l_1290 = &l_1291;
                    uint8_t *l_1296 = &g_34.f1;
                    int32_t **l_1301 = &g_734[0][6];
                    int i, j, k;
                    for (i = 0; i < 8; i++)
                    {
                        for (j = 0; j < 2; j++)
                        {
                            for (k = 0; k < 1; k++)
                                l_1282[i][j][k] = (void*)0;
                        }
                    }
                    for (i = 0; i < 6; i++)
                        l_1288[i] = (-1L);
                    if ((((*l_1290) = ((((l_1288[3] ^= (((p_15.f0 > (safe_rshift_func_int8_t_s_s((((*g_1105) = ((safe_unary_minus_func_uint8_t_u((*g_241))) , l_1190)) && (0x16L || (l_1286 = (safe_add_func_int16_t_s_s(((*p_16) = ((l_1207[2][0] >= (safe_mul_func_int16_t_s_s((safe_add_func_uint8_t_u_u((safe_lshift_func_int8_t_s_s((!(safe_add_func_uint16_t_u_u(((*l_1284) = ((p_17 >= (g_1278 , g_1278.f6)) || (((l_1283 = (((safe_rshift_func_int8_t_s_s(0L, 1)) != g_332.f5) != l_1228[4][2])) , (void*)0) != &g_925[8][4]))), l_1208))), 7)), (*g_241))), l_1207[0][2]))) > l_1285[0])), g_194))))), 0))) >= p_17) <= l_1228[0][4])) ^ p_17) == g_1289) , (void*)0)) == (void*)0))
                    { /* block id: 530 */
                        int32_t **l_1292 = &g_734[0][6];
                        int32_t *l_1293 = &l_1207[0][2];
                        int i, j, k;
                        (*l_1292) = (*g_906);
                        (*l_1293) &= 9L;
                        return p_15.f1;
                    }
                    else
                    { /* block id: 534 */
                        const int32_t *l_1295 = (void*)0;
                        const int32_t **l_1294 = &l_1295;
                        (*l_1294) = (void*)0;
                        if (l_1255)
                            continue;
                        if (l_1187.f0)
                            continue;
                    }
                    l_1302 = ((*l_1301) = func_85(((*l_1296) ^= 3UL), ((*g_225) = (safe_lshift_func_uint8_t_u_s((g_194 = (safe_lshift_func_uint16_t_u_u(7UL, 5))), 7)))));
                    for (g_1120.f0 = 0; (g_1120.f0 > 16); g_1120.f0 = safe_add_func_int64_t_s_s(g_1120.f0, 6))
                    { /* block id: 546 */
                        int32_t *l_1305 = &l_1283;
                        int32_t *l_1306 = &l_1184;
                        int32_t l_1307 = 0L;
                        int32_t *l_1308 = &l_1283;
                        int32_t l_1309 = (-1L);
                        int32_t *l_1310[5];
                        int i;
                        for (i = 0; i < 5; i++)
                            l_1310[i] = &l_1307;
                        l_1311--;
                        if (p_15.f1)
                            break;
                    }
                }
            }
            l_1184 &= (*l_1302);
            for (g_662 = (-21); (g_662 >= 1); g_662++)
            { /* block id: 555 */
                int16_t *l_1323 = &g_817;
                int32_t l_1324 = 0x8DEC59F8L;
                int32_t l_1334 = 0xF67B895AL;
                int64_t l_1363[6] = {0xD35717DA30E27B50LL,1L,1L,0xD35717DA30E27B50LL,1L,1L};
                int32_t l_1376[4][8] = {{5L,0xBE2F6CFFL,0xBE2F6CFFL,5L,0xF5BA5797L,0x52224E08L,0xF5BA5797L,5L},{0xBE2F6CFFL,0xF5BA5797L,0xBE2F6CFFL,(-3L),0x4B47CDC8L,0x4B47CDC8L,(-3L),0xBE2F6CFFL},{0xF5BA5797L,0xF5BA5797L,0x4B47CDC8L,0x52224E08L,0x675686D2L,0x52224E08L,0x4B47CDC8L,0xF5BA5797L},{0xF5BA5797L,0xBE2F6CFFL,(-3L),0x4B47CDC8L,0x4B47CDC8L,(-3L),0xBE2F6CFFL,0xF5BA5797L}};
                uint64_t l_1378 = 0x1D2C6CD9CC90E209LL;
                int32_t l_1399 = 0x7E118053L;
                int i, j;
                if (((*g_47) = ((safe_div_func_uint64_t_u_u((l_1318 == l_1318), (safe_div_func_int16_t_s_s(g_605.f8, ((safe_mul_func_uint16_t_u_u(0xE779L, 0xC343L)) ^ ((l_1324 = ((*l_1323) ^= ((*p_16) = l_1206))) , (safe_sub_func_uint8_t_u_u((safe_add_func_int32_t_s_s(((((((-8L) & ((l_1324 |= (g_164 , (((*g_241) = ((l_1329[0][4][0] != (void*)0) != l_1208)) <= p_15.f0))) <= l_1331)) , l_1324) , l_1332) == l_1333) , 0x306893F8L), l_1334)), p_17)))))))) | p_15.f1)))
                { /* block id: 562 */
                    uint32_t l_1341 = 0UL;
                    if (((safe_add_func_int8_t_s_s(((*g_225) = (-10L)), l_1206)) ^ ((safe_div_func_uint16_t_u_u((p_15.f1 == ((*g_241) = p_17)), (safe_lshift_func_uint8_t_u_s((l_1341 <= p_15.f1), 7)))) | (p_15 , ((*l_1323) = (*p_16))))))
                    { /* block id: 566 */
                        return p_17;
                    }
                    else
                    { /* block id: 568 */
                        uint16_t *l_1362 = &g_227[0][8][0];
                        int64_t *l_1364[7][3][6] = {{{(void*)0,&l_1363[3],&l_1363[3],&l_1363[3],&l_1363[3],(void*)0},{&l_1363[3],&l_1363[3],(void*)0,(void*)0,&l_1363[5],(void*)0},{(void*)0,(void*)0,&l_1363[0],(void*)0,(void*)0,&l_1363[3]}},{{(void*)0,&l_1363[3],(void*)0,(void*)0,&l_1363[3],&l_1363[3]},{&l_1363[3],&l_1363[5],&l_1363[5],&l_1363[3],&l_1363[0],&l_1363[3]},{(void*)0,&l_1363[3],(void*)0,&l_1363[3],(void*)0,&l_1363[3]}},{{&l_1363[0],(void*)0,&l_1363[0],(void*)0,(void*)0,(void*)0},{(void*)0,&l_1363[3],(void*)0,&l_1363[0],&l_1363[0],(void*)0},{&l_1363[5],&l_1363[5],&l_1363[3],&l_1363[0],&l_1363[3],(void*)0}},{{(void*)0,&l_1363[3],(void*)0,(void*)0,(void*)0,&l_1363[3]},{&l_1363[0],(void*)0,(void*)0,&l_1363[3],&l_1363[5],(void*)0},{(void*)0,&l_1363[3],&l_1363[3],&l_1363[3],&l_1363[3],(void*)0}},{{&l_1363[3],&l_1363[3],(void*)0,(void*)0,&l_1363[5],(void*)0},{(void*)0,(void*)0,&l_1363[0],(void*)0,(void*)0,&l_1363[3]},{(void*)0,&l_1363[3],(void*)0,(void*)0,&l_1363[3],&l_1363[3]}},{{&l_1363[3],&l_1363[5],&l_1363[5],&l_1363[3],&l_1363[0],&l_1363[3]},{(void*)0,&l_1363[3],(void*)0,&l_1363[3],(void*)0,&l_1363[3]},{&l_1363[0],(void*)0,&l_1363[0],(void*)0,(void*)0,(void*)0}},{{(void*)0,&l_1363[3],(void*)0,&l_1363[0],&l_1363[0],(void*)0},{&l_1363[5],&l_1363[5],&l_1363[3],&l_1363[0],&l_1363[3],(void*)0},{(void*)0,&l_1363[3],(void*)0,(void*)0,(void*)0,&l_1363[3]}}};
                        int32_t *l_1365 = &g_229;
                        int i, j, k;
                        p_15 = p_15;
                        (*g_1019) = (safe_mod_func_uint64_t_u_u((safe_add_func_uint8_t_u_u((safe_mod_func_int64_t_s_s((safe_rshift_func_uint8_t_u_u(p_15.f0, (+(g_332.f0 != ((safe_rshift_func_int16_t_s_s(((safe_mod_func_int32_t_s_s(((*l_1365) ^= (((l_1334 = (l_1207[0][0] |= (((*l_1302) >= 1UL) & (((((((*l_1362) = (safe_div_func_uint8_t_u_u((p_15.f0 & (safe_rshift_func_uint8_t_u_s(l_1334, 2))), (safe_add_func_uint8_t_u_u(((*g_241) = (((*l_1333) |= ((l_1361 = (p_15 , p_15.f0)) || p_17)) > p_15.f1)), (*g_225)))))) , l_1363[3]) ^ 0xE19A073A4C09FA2ELL) || 1UL) , (*l_1302)) , (*l_1302))))) ^ p_17) & 0x16019CBB6D618FF5LL)), p_15.f1)) > p_15.f1), (*p_16))) , g_925[6][6]))))), 18446744073709551615UL)), p_15.f0)), 0xACCFCEAE9CA546CCLL));
                        (*g_158) = p_15;
                        return p_15.f1;
                    }
                }
                else
                { /* block id: 581 */
                    int32_t *l_1366 = &l_1184;
                    int32_t *l_1367 = &g_196;
                    int32_t *l_1368 = &g_48;
                    int32_t *l_1369 = (void*)0;
                    int32_t *l_1370 = &g_48;
                    int32_t *l_1371 = &g_925[6][6];
                    int32_t *l_1372 = &l_1184;
                    int32_t *l_1373[6][2] = {{&l_1184,&l_1184},{&l_1184,&l_1184},{&l_1184,&l_1184},{&l_1184,&l_1184},{&l_1184,&l_1184},{&l_1184,&l_1184}};
                    int64_t *****l_1385 = &l_1383;
                    int64_t ****l_1387[10] = {&l_1384[2],&l_1384[2],(void*)0,&l_1384[2],&l_1384[2],(void*)0,&l_1384[2],&l_1384[2],(void*)0,&l_1384[2]};
                    int64_t *****l_1386 = &l_1387[8];
                    int i, j;
                    ++l_1378;
                    for (g_229 = 0; (g_229 >= 22); g_229 = safe_add_func_uint64_t_u_u(g_229, 5))
                    { /* block id: 585 */
                        return g_606.f6;
                    }
                    (*l_1318) = p_15;
                    l_1376[3][5] &= (((*l_1385) = l_1383) == ((*l_1386) = &l_1384[1]));
                }
                for (g_133 = 0; (g_133 > 27); g_133 = safe_add_func_int32_t_s_s(g_133, 7))
                { /* block id: 595 */
                    uint32_t l_1401 = 4294967291UL;
                    for (g_391.f0 = 1; (g_391.f0 >= 0); g_391.f0 -= 1)
                    { /* block id: 598 */
                        int32_t **l_1392 = &g_734[0][6];
                        int32_t *l_1398[1];
                        int32_t *l_1400[1];
                        int i, j, k;
                        for (i = 0; i < 1; i++)
                            l_1398[i] = &g_925[8][0];
                        for (i = 0; i < 1; i++)
                            l_1400[i] = &l_1399;
                        l_1324 = ((((safe_mul_func_int16_t_s_s(((*l_1323) = (((*l_1392) = func_85(g_227[(g_391.f0 + 7)][(g_391.f0 + 8)][g_391.f0], p_15.f1)) != &l_1207[0][2])), ((((p_15.f1 < p_15.f0) ^ (!(+((*g_241) & ((((&l_1363[2] != ((safe_add_func_uint16_t_u_u(((!((**g_996) , 0xA33E13FAL)) , p_17), p_15.f0)) , (void*)0)) , 0x7F2FA600L) , (**g_679)) & (*l_1302)))))) & 0x61B9B818L) == l_1324))) , (*g_612)) , 0x38F439B8L) > 0x320D7DC8L);
                        (*g_158) = ((l_1401 = ((p_15.f1 = 0xAAL) >= (l_1399 || 18446744073709551615UL))) , p_15);
                        (*l_1392) = (*g_906);
                    }
                    if (p_15.f1)
                        break;
                    (*g_1404) = l_1402;
                }
                l_1405 = (void*)0;
                for (g_849.f4 = (-7); (g_849.f4 <= (-19)); g_849.f4--)
                { /* block id: 613 */
                    if (l_1324)
                        goto lbl_1408;
                    if ((*l_1302))
                        continue;
                }
            }
        }
        (*g_158) = p_15;
    }
    else
    { /* block id: 620 */
        int32_t **l_1423 = (void*)0;
        int32_t l_1475 = 0x34C16327L;
        int32_t l_1477 = 0xCAA28B40L;
        int32_t *l_1537 = &l_1375[4];
        int32_t *l_1538[1];
        uint8_t l_1539 = 8UL;
        uint32_t **l_1558 = &g_1105;
        uint32_t ***l_1559 = &g_1104;
        int i;
        for (i = 0; i < 1; i++)
            l_1538[i] = &l_1477;
        (*g_1424) = &l_1375[4];
        for (p_17 = 0; (p_17 != 59); ++p_17)
        { /* block id: 624 */
            int32_t l_1433 = 1L;
            const uint16_t *l_1438 = &g_227[7][6][1];
            const uint16_t **l_1437 = &l_1438;
            int32_t l_1470[9][4] = {{0x7197DB72L,0x992E8BD5L,0x992E8BD5L,0x7197DB72L},{0x992E8BD5L,0x7197DB72L,0x992E8BD5L,0x992E8BD5L},{0x7197DB72L,0x7197DB72L,0x40BD74B5L,0x992E8BD5L},{0x992E8BD5L,0x40BD74B5L,0x40BD74B5L,0x992E8BD5L},{0x40BD74B5L,0x992E8BD5L,0x40BD74B5L,0x40BD74B5L},{0x992E8BD5L,0x992E8BD5L,0x7197DB72L,0x992E8BD5L},{0x992E8BD5L,0x40BD74B5L,0x40BD74B5L,0x992E8BD5L},{0x40BD74B5L,0x992E8BD5L,0x40BD74B5L,0x40BD74B5L},{0x992E8BD5L,0x992E8BD5L,0x7197DB72L,0x992E8BD5L}};
            uint8_t l_1516 = 6UL;
            int16_t l_1534 = 6L;
            int i, j;
            for (g_1076 = 0; (g_1076 == 59); g_1076 = safe_add_func_int64_t_s_s(g_1076, 3))
            { /* block id: 627 */
                return g_295;
            }
            for (p_15.f0 = 1; (p_15.f0 >= 0); p_15.f0 -= 1)
            { /* block id: 632 */
                int8_t l_1429 = 0x3BL;
                int64_t ***l_1469 = &g_611[1];
                int32_t l_1478 = 0x6E631BFBL;
                int8_t **l_1497 = &g_225;
                int8_t ** const *l_1496 = &l_1497;
                int8_t ** const **l_1495[8] = {&l_1496,&l_1496,&l_1496,&l_1496,&l_1496,&l_1496,&l_1496,&l_1496};
                int8_t * const **l_1499 = (void*)0;
                int8_t * const ***l_1498 = &l_1499;
                int8_t l_1535 = 0xDBL;
                int i;
                if (p_17)
                { /* block id: 633 */
                    uint16_t l_1432 = 1UL;
                    if (l_1429)
                        break;
                    if (((safe_add_func_int32_t_s_s(l_1432, l_1433)) || ((safe_lshift_func_uint16_t_u_s((*l_1263), 5)) && (((*l_1421) = 0x9B38L) || 0x5A87L))))
                    { /* block id: 636 */
                        return p_15.f0;
                    }
                    else
                    { /* block id: 638 */
                        const uint16_t ***l_1439[2][6][4] = {{{&l_1437,&l_1437,&l_1437,(void*)0},{&l_1437,&l_1437,&l_1437,&l_1437},{&l_1437,&l_1437,&l_1437,&l_1437},{&l_1437,&l_1437,(void*)0,&l_1437},{&l_1437,&l_1437,(void*)0,(void*)0},{&l_1437,&l_1437,&l_1437,(void*)0}},{{&l_1437,&l_1437,&l_1437,&l_1437},{&l_1437,&l_1437,&l_1437,&l_1437},{&l_1437,&l_1437,(void*)0,&l_1437},{&l_1437,&l_1437,(void*)0,(void*)0},{&l_1437,&l_1437,&l_1437,(void*)0},{&l_1437,&l_1437,&l_1437,&l_1437}}};
                        int32_t l_1456 = 0x603356D2L;
                        int i, j, k;
                        (*g_158) = ((g_1436 == (g_1440 = l_1437)) , ((*l_1318) = p_15));
                        (*l_1263) ^= p_17;
                        if ((*g_412))
                            break;
                    }
                }
                else
                { /* block id: 648 */
                    const uint8_t l_1457[7] = {252UL,252UL,252UL,252UL,252UL,252UL,252UL};
                    int32_t l_1476 = (-1L);
                    int32_t l_1479 = 1L;
                    int32_t l_1480 = 1L;
                    int i;
                    if ((l_1457[2] | (safe_add_func_int16_t_s_s(0x6FB4L, ((safe_lshift_func_int16_t_s_s((((*l_1421) = (safe_add_func_uint32_t_u_u((((safe_unary_minus_func_int32_t_s((p_15.f1 == (*g_412)))) >= (((p_15.f0 > (safe_mul_func_int16_t_s_s((((*g_225) = (p_15.f1 ^ ((*g_612) & 0xBF5043922A016451LL))) == (l_1470[4][0] = (l_1469 == (void*)0))), p_15.f1))) , 0x09L) <= 255UL)) , (*g_1105)), l_1429))) , g_34.f1), l_1457[2])) || l_1457[2])))))
                    { /* block id: 652 */
                        int32_t *l_1471 = (void*)0;
                        int32_t *l_1472 = &l_1184;
                        int32_t *l_1473 = &l_1470[4][2];
                        int32_t *l_1474[7] = {&g_196,&g_196,&g_196,&g_196,&g_196,&g_196,&g_196};
                        int i, j;
                        if (p_15.f0)
                            break;
                        --g_1481;
                        return (*g_1441);
                    }
                    else
                    { /* block id: 656 */
                        int16_t l_1503 = 0x701BL;
                        int32_t l_1517[10][2][2] = {{{0x4892C985L,8L},{0x13DD716EL,1L}},{{1L,0x13DD716EL},{8L,0x4892C985L}},{{8L,0x13DD716EL},{1L,1L}},{{0x13DD716EL,8L},{0x4892C985L,8L}},{{0x13DD716EL,1L},{1L,0x13DD716EL}},{{8L,0x4892C985L},{8L,0x13DD716EL}},{{1L,1L},{0x13DD716EL,8L}},{{0x4892C985L,8L},{0x13DD716EL,1L}},{{1L,0x13DD716EL},{8L,0x4892C985L}},{{8L,0x13DD716EL},{1L,1L}}};
                        int i, j, k;
                        if (p_17)
                            break;
                        (*g_47) = (l_1476 = (safe_add_func_int8_t_s_s(0xFCL, ((safe_rshift_func_uint16_t_u_u(((safe_rshift_func_uint16_t_u_u(((+((p_15.f1 == (safe_rshift_func_int8_t_s_u((((safe_add_func_int16_t_s_s(((7L == (l_1495[2] != l_1498)) ^ (safe_rshift_func_int8_t_s_s(((**l_1402) , (l_1503 &= (~(5L == 0x079CDABA52D880B5LL)))), (safe_mod_func_uint8_t_u_u((((**g_1104) = (safe_sub_func_uint64_t_u_u((safe_sub_func_uint8_t_u_u(((safe_div_func_uint32_t_u_u((safe_rshift_func_uint8_t_u_s((safe_div_func_uint16_t_u_u(((*l_1263) || 0x7B1D1D81L), l_1470[0][2])), 2)), p_15.f0)) , p_15.f1), l_1479)), p_15.f1))) > l_1516), 5L))))), (-1L))) < l_1517[2][1][0]) != p_17), 7))) != (-1L))) , p_15.f1), p_17)) | l_1429), 5)) < l_1478))));
                    }
                    for (g_106.f1 = 14; (g_106.f1 == 54); g_106.f1++)
                    { /* block id: 665 */
                        int8_t ***l_1521 = &l_1497;
                        (*l_1521) = l_1520[5];
                        return p_15.f0;
                    }
                }
                (*l_1263) = (g_1536 , p_17);
            }
        }
        l_1539++;
        (*g_1564) = func_85((((p_15.f0 , (safe_lshift_func_uint16_t_u_u((safe_mod_func_int8_t_s_s((-1L), (safe_sub_func_uint16_t_u_u(((*l_1537) , (safe_sub_func_int16_t_s_s((*l_1263), (((safe_rshift_func_int16_t_s_s(((*p_16) |= ((*l_1421) = (*l_1263))), (g_1552 , (safe_unary_minus_func_uint16_t_u((safe_lshift_func_int16_t_s_s((safe_lshift_func_uint16_t_u_s((((*l_1559) = l_1558) == l_1560), (((safe_rshift_func_int8_t_s_s(p_15.f1, p_15.f0)) ^ 1UL) , l_1563[0][4]))), g_391.f2))))))) <= (*l_1263)) != (*g_241))))), g_1257[1][1][0].f4)))), (*g_1441)))) <= (*g_225)) , 0x31L), (*l_1263));
    }
    for (g_1120.f4 = 0; (g_1120.f4 == (-10)); --g_1120.f4)
    { /* block id: 683 */
        uint16_t l_1581 = 0UL;
        int32_t l_1592 = (-1L);
        int32_t l_1593 = 1L;
        uint64_t l_1633[2];
        int32_t l_1653 = (-3L);
        int32_t l_1656 = (-1L);
        int32_t l_1657 = 0x56F4639FL;
        int32_t l_1658 = 1L;
        int32_t l_1659 = (-2L);
        int32_t l_1660 = 0x2506FA8FL;
        int i;
        for (i = 0; i < 2; i++)
            l_1633[i] = 0x292D6FF8C2F9165ELL;
        for (g_216.f0 = 2; (g_216.f0 >= 0); g_216.f0 -= 1)
        { /* block id: 686 */
            int32_t *l_1568 = &g_1289;
            const int16_t ***l_1578 = &l_1576;
            int16_t **l_1580[10] = {&l_1421,&l_1421,&l_1421,&l_1421,&l_1421,&l_1421,&l_1421,&l_1421,&l_1421,&l_1421};
            int16_t ***l_1579 = &l_1580[6];
            int32_t l_1588 = 0x4C2B8478L;
            int32_t l_1589 = 2L;
            uint32_t l_1595 = 0xF6B2FA14L;
            int32_t l_1655[1][2][9] = {{{3L,(-3L),(-3L),3L,(-3L),(-3L),3L,(-3L),(-3L)},{1L,0x13195919L,0x13195919L,1L,0x13195919L,0x13195919L,1L,0x13195919L,0x13195919L}}};
            uint32_t l_1673 = 0x355AFEA5L;
            int i, j, k;
            if ((((*g_225) = (((g_1567[3][6][0] , l_1568) == (void*)0) , (-3L))) >= (safe_div_func_uint8_t_u_u(1UL, (p_15.f1 = (~((safe_unary_minus_func_int64_t_s((((((p_15.f0 , ((safe_add_func_int16_t_s_s((!248UL), (((*l_1578) = l_1576) == ((*l_1579) = &p_16)))) , 1UL)) ^ g_925[0][3]) , g_295) && (*g_1441)) , p_15.f0))) > l_1581)))))))
            { /* block id: 691 */
                uint8_t *l_1582 = &l_1563[3][0];
                (*g_1424) = func_85(((*l_1582) = p_15.f1), (*g_225));
            }
            else
            { /* block id: 694 */
                const int64_t l_1583 = 1L;
                int32_t l_1590[5][9][5] = {{{0x47DC3E15L,0x5C7BEA32L,0x0814267AL,(-1L),0x0814267AL},{(-1L),0xB7CA52CFL,(-7L),(-1L),(-6L)},{0x5C7BEA32L,0x47DC3E15L,7L,0x5C7BEA32L,0x95A84C06L},{(-7L),0xB6FE84EBL,8L,(-6L),0xAE84A9E9L},{0x95A84C06L,0x47DC3E15L,0x4DD4EB46L,0L,0L},{0x72C98EB7L,0xB7CA52CFL,0x72C98EB7L,0x71AA9A94L,0x979D445CL},{4L,(-9L),0x88423F13L,7L,0x4DD4EB46L},{0xAE84A9E9L,0L,(-6L),0x61F0D702L,(-1L)},{(-9L),1L,0x88423F13L,0x4DD4EB46L,0x5C7BEA32L}},{{0x72C98EB7L,0L,0x7A5D6EA7L,0L,1L},{7L,4L,0L,0xBFA23657L,4L},{1L,0xB6FE84EBL,(-7L),0xFD837190L,0x979D445CL},{0L,(-9L),(-4L),0xBFA23657L,0x88423F13L},{8L,0L,(-1L),0L,8L},{(-4L),7L,(-9L),0x4DD4EB46L,1L},{(-1L),(-10L),0xCBC10AC2L,0x61F0D702L,0x6A89D29AL},{7L,0L,(-1L),7L,1L},{(-1L),0x61F0D702L,(-7L),0x71AA9A94L,8L}},{{1L,(-4L),(-8L),0x0814267AL,0x88423F13L},{0xAE84A9E9L,7L,9L,(-1L),0x979D445CL},{0x4DD4EB46L,7L,0x88423F13L,(-9L),4L},{0xAE84A9E9L,0xF2D4DB50L,1L,0x61F0D702L,1L},{1L,1L,0x95A84C06L,4L,0x5C7BEA32L},{(-1L),0xB6FE84EBL,0x7A5D6EA7L,0xF2D4DB50L,(-1L)},{7L,0x4DD4EB46L,(-8L),0xBFA23657L,0x4DD4EB46L},{(-1L),0xB6FE84EBL,0xFE12DC7BL,0x4277CCA8L,0x979D445CL},{(-4L),1L,(-4L),(-8L),0x0814267AL}},{{8L,0xF2D4DB50L,0xCBC10AC2L,0L,0x38504C66L},{0L,7L,0xD1914A2FL,4L,1L},{1L,7L,0xCBC10AC2L,0x541F651EL,0x380853A7L},{7L,(-4L),(-4L),7L,(-9L)},{0x72C98EB7L,0x61F0D702L,0xFE12DC7BL,(-1L),8L},{(-9L),0L,(-8L),0x88423F13L,0x0814267AL},{0xAE84A9E9L,(-10L),0x7A5D6EA7L,(-1L),0xCBC10AC2L},{4L,7L,0x95A84C06L,7L,4L},{0x7A5D6EA7L,0L,1L,0x541F651EL,(-1L)}},{{1L,(-9L),0x88423F13L,4L,0x56A2CE2DL},{0x72C98EB7L,0xB6FE84EBL,9L,0L,(-1L)},{(-9L),4L,(-8L),(-8L),4L},{(-1L),0L,(-7L),0x4277CCA8L,0xCBC10AC2L},{0L,1L,(-1L),0xBFA23657L,0x0814267AL},{0x38504C66L,0L,0xCBC10AC2L,0xF2D4DB50L,8L},{0L,(-9L),(-9L),4L,(-9L)},{(-1L),7L,(-1L),0x71AA9A94L,(-1L)},{(-1L),0x4DD4EB46L,6L,(-1L),0x56A2CE2DL}}};
                int16_t l_1594 = (-7L);
                int32_t **l_1676[10];
                int i, j, k;
                for (i = 0; i < 10; i++)
                    l_1676[i] = &g_734[0][6];
                for (l_1374 = 1; (l_1374 <= 6); l_1374 += 1)
                { /* block id: 697 */
                    int32_t l_1591 = 0xC016C924L;
                    int32_t l_1606 = 0x33B29554L;
                    int8_t *****l_1607 = &g_355;
                    int i, j, k;
                    if (l_1583)
                    { /* block id: 698 */
                        int32_t *l_1584 = &g_196;
                        int32_t *l_1585 = &l_1375[4];
                        int32_t *l_1586 = &l_1375[2];
                        int32_t *l_1587[5][5][6] = {{{(void*)0,&g_925[6][6],(void*)0,&g_229,(void*)0,&g_229},{&g_48,&g_925[1][2],&g_48,(void*)0,(void*)0,(void*)0},{(void*)0,&g_925[6][6],(void*)0,&g_48,&g_48,(void*)0},{&g_4,&g_4,&l_1375[0],&g_48,&g_925[6][6],(void*)0},{(void*)0,&l_1375[0],(void*)0,(void*)0,(void*)0,&l_1375[0]}},{{&g_48,(void*)0,(void*)0,&g_229,&g_4,(void*)0},{(void*)0,&g_229,&l_1375[0],&l_1375[0],&g_229,(void*)0},{&l_1375[0],&g_229,(void*)0,(void*)0,&g_4,(void*)0},{(void*)0,(void*)0,&g_48,(void*)0,(void*)0,&g_229},{(void*)0,&l_1375[0],(void*)0,(void*)0,&g_925[6][6],&g_925[6][6]}},{{&l_1375[0],&g_4,&g_4,&l_1375[0],&g_48,&g_925[6][6]},{(void*)0,&g_925[6][6],(void*)0,&g_229,(void*)0,&g_229},{&g_48,&g_925[1][2],&g_48,(void*)0,(void*)0,(void*)0},{(void*)0,&g_925[6][6],(void*)0,&g_48,&g_48,(void*)0},{&g_4,&g_4,&l_1375[0],&g_48,&g_925[6][6],(void*)0}},{{(void*)0,&l_1375[0],(void*)0,(void*)0,(void*)0,&l_1375[0]},{&g_48,(void*)0,(void*)0,&g_229,&g_4,(void*)0},{(void*)0,&g_229,&l_1375[0],&l_1375[0],&g_229,(void*)0},{&l_1375[0],&g_229,(void*)0,(void*)0,&g_4,(void*)0},{(void*)0,(void*)0,&g_48,(void*)0,(void*)0,&g_229}},{{(void*)0,&l_1375[0],(void*)0,(void*)0,&g_925[6][6],&g_925[6][6]},{&l_1375[0],&g_4,&g_4,&l_1375[0],&g_48,&g_925[6][6]},{(void*)0,&g_925[6][6],(void*)0,&g_229,(void*)0,&g_229},{&g_48,&g_925[1][2],&g_48,(void*)0,(void*)0,(void*)0},{(void*)0,&g_925[6][6],(void*)0,&g_48,&g_48,(void*)0}}};
                        uint16_t *l_1609 = &l_1581;
                        uint64_t *l_1612 = &g_41;
                        int i, j, k;
                        l_1595++;
                        (*l_1584) = (g_1598 , (safe_unary_minus_func_int32_t_s(((safe_mul_func_int16_t_s_s((g_1120.f8 || ((safe_add_func_uint64_t_u_u(((*l_1612) ^= ((p_15.f0 & (l_1590[3][5][3] |= (((*l_1607) = (((*l_1609) &= (safe_sub_func_uint8_t_u_u((g_856 , l_1606), (((void*)0 != l_1607) > (&g_355 != l_1608))))) , (*l_1607))) == g_1610))) & 1UL)), 0x1BB7D9771AB1EDAELL)) >= l_1595)), 0xCA26L)) <= 0x606F6E60L))));
                        return p_15.f1;
                    }
                    else
                    { /* block id: 706 */
                        const struct S1 *l_1613[7][6][5] = {{{&g_1598,&g_1552,(void*)0,(void*)0,&g_1598},{&g_216,&g_1257[1][1][2],(void*)0,(void*)0,&g_728},{&g_216,(void*)0,&g_1598,&g_391,&g_1257[1][1][2]},{(void*)0,&g_1598,(void*)0,&g_391,(void*)0},{&g_728,(void*)0,&g_216,(void*)0,&g_216},{&g_216,(void*)0,&g_847[3],&g_847[1],&g_1257[1][0][1]}},{{&g_847[1],&g_1598,(void*)0,(void*)0,&g_1257[1][1][0]},{(void*)0,&g_216,(void*)0,&g_216,&g_728},{&g_847[1],(void*)0,&g_1120,&g_849,&g_216},{(void*)0,&g_1120,&g_1120,&g_1598,&g_216},{&g_216,&g_1598,&g_1120,&g_216,(void*)0},{&g_1552,&g_849,(void*)0,&g_847[1],&g_1257[1][1][2]}},{{&g_847[7],(void*)0,(void*)0,(void*)0,&g_216},{&g_1598,&g_216,&g_847[7],&g_216,&g_847[3]},{&g_391,&g_849,&g_216,&g_216,(void*)0},{(void*)0,&g_847[3],(void*)0,(void*)0,&g_1257[1][0][1]},{&g_849,&g_847[1],&g_1257[0][0][0],&g_847[1],&g_849},{(void*)0,&g_849,(void*)0,&g_216,&g_216}},{{&g_847[3],&g_1257[1][1][0],&g_216,&g_1598,&g_847[1]},{&g_216,(void*)0,&g_216,&g_849,&g_216},{&g_1120,&g_1598,&g_391,&g_216,&g_849},{&g_216,&g_1257[3][1][2],(void*)0,&g_1257[1][1][0],&g_1257[1][0][1]},{&g_847[7],&g_847[7],&g_1257[1][0][1],&g_847[7],(void*)0},{&g_1120,&g_391,&g_216,(void*)0,&g_847[3]}},{{&g_1120,&g_391,(void*)0,&g_1552,&g_216},{&g_847[7],&g_216,&g_1257[1][1][2],(void*)0,&g_1257[1][1][2]},{&g_216,&g_216,&g_728,&g_1257[1][0][1],(void*)0},{&g_1120,(void*)0,&g_1598,&g_728,&g_216},{&g_216,&g_847[7],&g_391,(void*)0,&g_216},{&g_847[3],(void*)0,&g_849,&g_1257[3][1][2],&g_728}},{{(void*)0,&g_216,&g_1257[3][1][2],(void*)0,&g_1257[1][1][0]},{&g_849,&g_216,&g_1120,(void*)0,&g_1120},{(void*)0,&g_391,&g_1598,&g_1120,&g_391},{&g_391,&g_391,&g_1598,(void*)0,(void*)0},{&g_1598,&g_847[7],&g_1120,&g_391,(void*)0},{&g_847[7],&g_1257[3][1][2],&g_1257[3][1][2],&g_847[7],&g_1120}},{{&g_1552,&g_1598,&g_849,&g_1257[0][0][0],&g_1120},{&g_216,(void*)0,&g_391,&g_1120,(void*)0},{(void*)0,&g_1257[1][1][0],&g_1598,&g_1257[0][0][0],&g_849},{&g_847[1],&g_849,&g_728,&g_847[7],(void*)0},{(void*)0,&g_847[1],&g_1257[1][1][2],&g_391,&g_1598},{&g_847[7],&g_847[3],(void*)0,(void*)0,&g_216}}};
                        const struct S1 **l_1614 = &l_1613[2][4][2];
                        uint16_t *l_1630[3];
                        int32_t *l_1632 = &l_1591;
                        int32_t **l_1635 = (void*)0;
                        int32_t **l_1636 = &g_734[1][5];
                        int i, j, k;
                        for (i = 0; i < 3; i++)
                            l_1630[i] = &l_1581;
                        (*l_1614) = l_1613[2][1][4];
                        (*g_1634) = func_85(((safe_add_func_uint16_t_u_u(65533UL, ((***l_1579) = ((void*)0 != g_1617)))) , 0xAAL), ((((((safe_unary_minus_func_uint8_t_u(((safe_mul_func_int16_t_s_s(((l_1632 = func_85(((((1L > 0xD83CDFA8L) , ((p_17 >= (((l_1583 && (safe_add_func_int64_t_s_s((safe_add_func_uint16_t_u_u((((l_1588 = (g_1631 = (g_227[7][2][0] = ((safe_lshift_func_uint16_t_u_u(0xD4ABL, 1)) | g_1567[3][6][0].f6)))) != l_1581) & 0x9A02L), 0x89CAL)), 0L))) & l_1592) && 1L)) ^ p_15.f1)) , g_332.f0) | 0x380EL), p_17)) != &g_196), l_1581)) == 1UL))) >= g_728.f6) ^ 0x53F03941E7FC22D4LL) > 0xADL) || 0x4544FB1AL) && l_1633[1]));
                        if (p_15.f1)
                            continue;
                        (*l_1636) = (void*)0;
                    }
                    return l_1593;
                }
                for (g_295 = 0; (g_295 <= 2); g_295 += 1)
                { /* block id: 721 */
                    int32_t *l_1637 = &g_229;
                    int32_t l_1651 = 6L;
                    int32_t l_1652 = 0xAEADD054L;
                    int32_t l_1654[8][8][4] = {{{(-9L),0xECDE0CB5L,0xA6B1B7ACL,0x43BCDCDFL},{1L,0x4B054526L,6L,(-1L)},{0xA6B1B7ACL,5L,1L,(-1L)},{1L,0x4B054526L,0xB3A9FD77L,0x0DDC85D0L},{0x14F8BA7FL,(-1L),0xF8B35BB2L,(-7L)},{1L,(-1L),1L,0x807BE79CL},{0xF7934910L,0xE55730E2L,1L,0x43BCDCDFL},{(-7L),(-1L),(-1L),0xE55730E2L}},{{0x9CC4A364L,(-1L),(-1L),1L},{(-7L),0x852C2426L,1L,0x4B054526L},{0xF7934910L,5L,1L,0x91DD94E0L},{1L,0x91DD94E0L,0xF8B35BB2L,(-1L)},{0x14F8BA7FL,0L,0x9CC4A364L,(-1L)},{0xBA93A3E0L,0x43BCDCDFL,0x416CD5A0L,0x852C2426L},{(-9L),0x43BCDCDFL,0x025E9285L,(-1L)},{(-1L),0L,(-9L),(-1L)}},{{0xB3A9FD77L,0x91DD94E0L,(-1L),0x91DD94E0L},{0x6004AEBEL,5L,(-7L),0x4B054526L},{0xA6B1B7ACL,0x852C2426L,1L,1L},{(-1L),(-1L),1L,0xE55730E2L},{(-1L),(-1L),1L,0x43BCDCDFL},{0xA6B1B7ACL,0xE55730E2L,(-7L),0x807BE79CL},{0x6004AEBEL,(-1L),(-1L),(-7L)},{0xB3A9FD77L,(-1L),(-9L),0x0DDC85D0L}},{{(-1L),0xC0EA8BF9L,0x025E9285L,(-1L)},{(-9L),0L,0x416CD5A0L,(-1L)},{0xBA93A3E0L,0xC0EA8BF9L,0x9CC4A364L,0x0DDC85D0L},{0x14F8BA7FL,(-1L),0xF8B35BB2L,(-7L)},{1L,(-1L),1L,0x807BE79CL},{0xF7934910L,0xE55730E2L,1L,0x43BCDCDFL},{(-7L),(-1L),(-1L),0xE55730E2L},{0x9CC4A364L,(-1L),(-1L),1L}},{{(-7L),0x852C2426L,1L,0x4B054526L},{0xF7934910L,5L,1L,0x91DD94E0L},{1L,0x91DD94E0L,0xF8B35BB2L,(-1L)},{0x14F8BA7FL,0L,0x9CC4A364L,(-1L)},{0xBA93A3E0L,0x43BCDCDFL,0x416CD5A0L,0x852C2426L},{(-9L),0x43BCDCDFL,0x025E9285L,(-1L)},{(-1L),0L,(-9L),(-1L)},{0xB3A9FD77L,0x91DD94E0L,(-1L),0x91DD94E0L}},{{0x6004AEBEL,5L,(-7L),0x4B054526L},{0xA6B1B7ACL,0x852C2426L,1L,1L},{(-1L),(-1L),1L,0xE55730E2L},{(-1L),(-1L),1L,0x43BCDCDFL},{0xA6B1B7ACL,0xE55730E2L,(-7L),0x807BE79CL},{0x6004AEBEL,(-1L),(-1L),(-7L)},{0xB3A9FD77L,(-1L),(-9L),0x0DDC85D0L},{(-1L),0xC0EA8BF9L,0x025E9285L,(-1L)}},{{(-9L),0L,0x416CD5A0L,(-1L)},{0xBA93A3E0L,0xC0EA8BF9L,0x9CC4A364L,0x0DDC85D0L},{0x14F8BA7FL,(-1L),0xF8B35BB2L,(-7L)},{1L,(-1L),5L,0x852C2426L},{1L,0x807BE79CL,0x416CD5A0L,0x0DDC85D0L},{(-1L),(-1L),0xA6B1B7ACL,0x807BE79CL},{1L,5L,0xA6B1B7ACL,(-1L)},{(-1L),0L,0x416CD5A0L,0xC0EA8BF9L}},{{1L,0L,5L,(-1L)},{5L,(-1L),1L,0x91DD94E0L},{1L,(-1L),1L,(-1L)},{(-4L),0x0DDC85D0L,0xF8B35BB2L,0L},{0xB3A9FD77L,0x0DDC85D0L,0xF7934910L,(-1L)},{0xA6B1B7ACL,(-1L),0xB3A9FD77L,0x91DD94E0L},{0x9CC4A364L,(-1L),0x5679F94DL,(-1L)},{6L,0L,(-1L),0xC0EA8BF9L}}};
                    int i, j, k;
                    if (((*l_1637) = p_17))
                    { /* block id: 723 */
                        uint64_t *l_1647 = &l_1633[0];
                        int32_t *l_1648[3][10][1] = {{{&g_196},{&g_925[5][8]},{&g_925[5][8]},{&g_196},{&g_4},{&g_925[6][6]},{&l_1589},{(void*)0},{&l_1589},{&g_925[6][6]}},{{&g_4},{&g_196},{&g_925[5][8]},{&g_925[5][8]},{&g_196},{&g_4},{&g_925[6][6]},{&l_1589},{(void*)0},{&l_1589}},{{&g_925[6][6]},{&g_4},{&g_196},{&g_925[5][8]},{&g_925[5][8]},{&g_196},{&g_4},{&g_925[6][6]},{&l_1589},{(void*)0}}};
                        int i, j, k;
                        if (p_17)
                            break;
                        l_1455 &= (safe_lshift_func_uint16_t_u_s((*g_1441), (g_1640 , (((0xEEC49419L != (((**l_1560) = (safe_mul_func_int8_t_s_s(p_15.f1, (safe_mod_func_uint64_t_u_u(((*l_1647) ^= 18446744073709551615UL), l_1594))))) || (0UL < (*g_1441)))) || (((*l_1637) = (p_17 <= 0x1DB830D3L)) < p_17)) < g_34.f1))));
                        if ((*g_1191))
                            continue;
                    }
                    else
                    { /* block id: 730 */
                        int32_t *l_1649 = &l_1593;
                        int32_t *l_1650[4];
                        uint64_t l_1661 = 18446744073709551613UL;
                        int i;
                        for (i = 0; i < 4; i++)
                            l_1650[i] = &g_925[5][3];
                        l_1661--;
                    }
                    for (l_1659 = (-18); (l_1659 == (-22)); l_1659 = safe_sub_func_uint64_t_u_u(l_1659, 9))
                    { /* block id: 735 */
                        int32_t *l_1666 = &l_1658;
                        int32_t *l_1667 = &l_1655[0][0][5];
                        int32_t *l_1668 = &l_1184;
                        int32_t *l_1669 = &l_1655[0][0][5];
                        int32_t *l_1670[5];
                        int32_t l_1671[4] = {0xBFD71B73L,0xBFD71B73L,0xBFD71B73L,0xBFD71B73L};
                        int i;
                        for (i = 0; i < 5; i++)
                            l_1670[i] = &l_1592;
                        l_1673++;
                    }
                    (*g_996) = (*g_996);
                }
                g_1677 = &l_1659;
            }
        }
        return (*g_1441);
    }
    return l_1563[0][4];
}


/* ------------------------------------------ */
/* 
 * reads : g_4 g_34 g_41 g_3 g_47 g_33 g_180.f7 g_225 g_133 g_216.f0 g_227 g_412 g_424 g_180.f1 g_166 g_196 g_391.f4 g_241 g_194 g_48 g_487 g_216.f4 g_216.f5 g_12 g_137 g_522 g_124 g_158 g_106 g_180.f2 g_216.f6 g_598 g_92 g_605 g_606 g_611 g_391.f0 g_612 g_180.f4 g_295 g_229 g_679 g_355 g_216.f3 g_728 g_391.f6 g_764 g_769
 * writes: g_12 g_34 g_41 g_3 g_48 g_33 g_227 g_196 g_424 g_164 g_166 g_391.f4 g_487 g_216.f4 g_295 g_137 g_106.f0 g_599 g_92 g_291 g_651 g_229 g_662 g_611 g_412 g_734 g_728.f0
 */
static struct S0  func_18(int64_t  p_19, const int16_t * p_20, int32_t  p_21)
{ /* block id: 6 */
    int16_t * const l_32 = &g_33;
    const uint8_t *l_58 = (void*)0;
    struct S0 *l_59 = &g_34;
    int32_t l_404 = 3L;
    int32_t l_416 = 0x1372DB74L;
    int32_t l_417 = 0xB4A36ACEL;
    int32_t l_419 = 9L;
    int32_t l_420 = 1L;
    int32_t l_421 = 0xDD1E3549L;
    int32_t l_423 = 0x1E380211L;
    int64_t l_433[6] = {0x56894C693E4D5C52LL,0x56894C693E4D5C52LL,0x56894C693E4D5C52LL,0x56894C693E4D5C52LL,0x56894C693E4D5C52LL,0x56894C693E4D5C52LL};
    int8_t **l_437 = (void*)0;
    int8_t ***l_436 = &l_437;
    int64_t l_439 = 1L;
    uint32_t *l_440 = &g_164;
    int32_t l_441[6][6][7] = {{{0x277BD725L,6L,0x35158300L,0x04E397CAL,8L,0L,(-1L)},{0xC36656CEL,0x0F40DD39L,(-9L),0xC7DA0AB8L,0xC7DA0AB8L,(-9L),0x0F40DD39L},{0x277BD725L,6L,0x35158300L,0x04E397CAL,8L,0L,(-1L)},{0xC36656CEL,0x0F40DD39L,(-9L),0xC7DA0AB8L,0xC7DA0AB8L,(-9L),0x0F40DD39L},{0x277BD725L,6L,0x35158300L,0x04E397CAL,8L,0L,(-1L)},{0xC36656CEL,0x0F40DD39L,(-9L),0xC7DA0AB8L,0xC7DA0AB8L,(-9L),0x0F40DD39L}},{{0x277BD725L,6L,0x35158300L,0x04E397CAL,8L,0L,(-1L)},{0xC36656CEL,0x0F40DD39L,(-9L),0xC7DA0AB8L,0xC7DA0AB8L,(-9L),0x0F40DD39L},{0x277BD725L,6L,0x35158300L,0x04E397CAL,8L,0L,(-1L)},{0xC36656CEL,0x0F40DD39L,(-9L),0xC7DA0AB8L,0xC7DA0AB8L,(-9L),0x0F40DD39L},{0x277BD725L,6L,0x35158300L,0x04E397CAL,8L,0L,(-1L)},{0xC36656CEL,0x0F40DD39L,(-9L),0xC7DA0AB8L,0xC7DA0AB8L,(-9L),0x0F40DD39L}},{{0x277BD725L,6L,0x35158300L,0x04E397CAL,8L,0L,(-1L)},{0xC36656CEL,0x0F40DD39L,(-9L),0xC7DA0AB8L,0xC7DA0AB8L,(-9L),0x0F40DD39L},{0x277BD725L,6L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)},{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)}},{{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)},{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)},{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)}},{{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)},{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)},{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)}},{{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)},{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)},{(-2L),0xD2BDD0B4L,8L,(-8L),0x277BD725L,0x04E397CAL,0x62C5FE58L},{0x337ED4D8L,(-8L),0xC7DA0AB8L,0xC36656CEL,0xC36656CEL,0xC7DA0AB8L,(-8L)}}};
    uint32_t l_547[8];
    uint32_t l_652 = 2UL;
    int64_t * const *l_731 = (void*)0;
    int32_t *l_735 = &g_196;
    int32_t l_748[9] = {1L,1L,1L,1L,1L,1L,1L,1L,1L};
    const uint32_t l_762 = 1UL;
    int32_t l_838[9][4][6] = {{{8L,0xAE7F1EB7L,0x4B08AE41L,0x4B08AE41L,0xAE7F1EB7L,8L},{0xA58BBA93L,0xFE79AB76L,0xD91E8C78L,0xAE7F1EB7L,0x1DB74F1AL,0xFE79AB76L},{0x1DB74F1AL,0xA58BBA93L,0x4B08AE41L,0xE016FEDCL,1L,0x94475376L},{0x1DB74F1AL,0xD91E8C78L,0xE016FEDCL,0xAE7F1EB7L,(-7L),0L}},{{0xA58BBA93L,0x1DB74F1AL,0x5F952647L,0x4B08AE41L,1L,1L},{0xA58BBA93L,0L,0L,0xA58BBA93L,(-7L),0x4B08AE41L},{0x94475376L,0xA58BBA93L,0xD91E8C78L,0x5F952647L,0x94475376L,1L},{0xA58BBA93L,0x4B08AE41L,0xE016FEDCL,1L,0x94475376L,0x5F952647L}},{{0xAE7F1EB7L,0xA58BBA93L,(-2L),0x4B08AE41L,(-7L),0xA58BBA93L},{(-7L),0L,0xE016FEDCL,0x1DB74F1AL,0x1DB74F1AL,0xE016FEDCL},{(-7L),(-7L),0xD91E8C78L,0x4B08AE41L,8L,0x94475376L},{0xAE7F1EB7L,(-2L),0L,1L,0x1DB74F1AL,0xD91E8C78L}},{{0xA58BBA93L,0xAE7F1EB7L,0L,0x5F952647L,(-7L),0x94475376L},{0x94475376L,0x5F952647L,0xD91E8C78L,0xA58BBA93L,0x94475376L,0xE016FEDCL},{0xA58BBA93L,0x94475376L,0xE016FEDCL,0xE016FEDCL,0x94475376L,0xA58BBA93L},{0xAE7F1EB7L,0x5F952647L,(-2L),0x94475376L,(-7L),0x5F952647L}},{{(-7L),0xAE7F1EB7L,0xE016FEDCL,0xD91E8C78L,0x1DB74F1AL,1L},{(-7L),(-2L),0xD91E8C78L,0x94475376L,8L,0x4B08AE41L},{0xAE7F1EB7L,(-7L),0L,0xE016FEDCL,0x1DB74F1AL,0x1DB74F1AL},{0xA58BBA93L,0L,0L,0xA58BBA93L,(-7L),0x4B08AE41L}},{{0x94475376L,0xA58BBA93L,0xD91E8C78L,0x5F952647L,0x94475376L,1L},{0xA58BBA93L,0x4B08AE41L,0xE016FEDCL,1L,0x94475376L,0x5F952647L},{0xAE7F1EB7L,0xA58BBA93L,(-2L),0x4B08AE41L,(-7L),0xA58BBA93L},{(-7L),0L,0xE016FEDCL,0x1DB74F1AL,0x1DB74F1AL,0xE016FEDCL}},{{(-7L),(-7L),0xD91E8C78L,0x4B08AE41L,8L,0x94475376L},{0xAE7F1EB7L,(-2L),0L,1L,0x1DB74F1AL,0xD91E8C78L},{0xA58BBA93L,0xAE7F1EB7L,0L,0x5F952647L,(-7L),0x94475376L},{0x94475376L,0x5F952647L,0xD91E8C78L,0xA58BBA93L,0x94475376L,0xE016FEDCL}},{{0xA58BBA93L,0x94475376L,0xE016FEDCL,0xE016FEDCL,0x94475376L,0xA58BBA93L},{0xAE7F1EB7L,0x5F952647L,(-2L),0x94475376L,(-7L),0x5F952647L},{(-7L),0xAE7F1EB7L,0xE016FEDCL,0xD91E8C78L,0x1DB74F1AL,1L},{(-7L),(-2L),0xD91E8C78L,0x94475376L,8L,0x4B08AE41L}},{{0xAE7F1EB7L,(-7L),0L,0xE016FEDCL,0x1DB74F1AL,0x1DB74F1AL},{0xA58BBA93L,0L,0L,0xA58BBA93L,(-7L),0x4B08AE41L},{0x94475376L,0xA58BBA93L,0xD91E8C78L,0x5F952647L,0x94475376L,1L},{0xA58BBA93L,0x4B08AE41L,0xE016FEDCL,1L,0x94475376L,0x5F952647L}}};
    uint32_t l_841[4][10] = {{0xDD11D128L,0xDD11D128L,18446744073709551615UL,0xDD11D128L,0xDD11D128L,0xDD11D128L,3UL,3UL,0xDD11D128L,3UL},{3UL,18446744073709551615UL,18446744073709551615UL,3UL,18446744073709551615UL,18446744073709551615UL,3UL,18446744073709551615UL,18446744073709551615UL,3UL},{18446744073709551615UL,3UL,18446744073709551615UL,18446744073709551615UL,3UL,18446744073709551615UL,18446744073709551615UL,3UL,18446744073709551615UL,18446744073709551615UL},{3UL,3UL,0xDD11D128L,3UL,3UL,0xDD11D128L,3UL,3UL,0xDD11D128L,3UL}};
    int32_t l_893[6][9] = {{0L,0L,3L,0xB25C2370L,0xDC9A403FL,0xB25C2370L,3L,0L,0L},{0L,0x6F9EAC7FL,0L,0xB25C2370L,0L,0x6F9EAC7FL,0L,0L,0x6F9EAC7FL},{0xB25C2370L,0x6F9EAC7FL,3L,0x6F9EAC7FL,0xB25C2370L,0xBD8A8CBBL,0xBD8A8CBBL,0xB25C2370L,0x6F9EAC7FL},{0L,0L,0L,0xBD8A8CBBL,3L,3L,0xBD8A8CBBL,0L,0L},{0L,0L,0xBD8A8CBBL,3L,3L,0xBD8A8CBBL,0L,0L,0L},{0x6F9EAC7FL,0xB25C2370L,0xBD8A8CBBL,0xBD8A8CBBL,0xB25C2370L,0x6F9EAC7FL,3L,0x6F9EAC7FL,0xB25C2370L}};
    int8_t *l_912 = &g_847[1].f4;
    struct S0 l_934 = {0xD1L,0xEFL};
    int64_t l_1011 = (-1L);
    uint64_t l_1034 = 5UL;
    struct S1 *l_1103 = (void*)0;
    int i, j, k;
    for (i = 0; i < 8; i++)
        l_547[i] = 0xBEAA2B06L;
    for (p_21 = 0; (p_21 != 2); p_21++)
    { /* block id: 9 */
        const int16_t l_26 = 0x76D9L;
        int16_t *l_27 = &g_12;
        int8_t *l_44 = (void*)0;
        int32_t l_45 = (-2L);
        int8_t *l_46 = &g_34.f0;
        uint8_t *l_51[7][3][4] = {{{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0}},{{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0}},{{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0}},{{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0}},{{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0}},{{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0}},{{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0},{(void*)0,(void*)0,(void*)0,(void*)0}}};
        int32_t l_52 = (-3L);
        uint32_t l_405 = 0x385D3454L;
        const struct S0 l_406 = {0xFCL,0x2AL};
        int32_t l_407 = 1L;
        int8_t **l_409 = &l_44;
        int8_t ***l_408 = &l_409;
        uint16_t *l_410 = &g_227[6][7][0];
        int32_t l_418 = 0x4E4C0E1AL;
        int32_t l_422 = 0xB7BCCE4DL;
        int i, j, k;
        (*g_47) = (((g_4 , ((*l_46) = (l_45 = ((((void*)0 != &g_12) != (safe_mul_func_int16_t_s_s(l_26, ((*l_27) = (0x8BEE6DABL & 4294967295UL))))) >= (safe_div_func_uint32_t_u_u(0UL, func_30(l_32))))))) | 1L) , l_45);
        if (p_19)
            break;
        if ((((safe_rshift_func_int16_t_s_u(((*l_32) = ((((--g_34.f1) < 1UL) && func_55(l_58, l_59)) ^ ((*l_410) ^= (((*l_408) = ((safe_add_func_uint8_t_u_u(((l_58 == l_51[3][1][3]) , (l_404 > ((((((p_19 < (((((((*g_225) = (*g_225)) | l_26) != g_133) > l_405) , l_406) , l_404)) == g_216.f0) > l_404) , p_21) , p_19) || p_19))), l_407)) , (void*)0)) == &g_225)))), l_404)) == l_406.f1) ^ l_404))
        { /* block id: 171 */
            (*g_412) = p_21;
        }
        else
        { /* block id: 173 */
            int32_t *l_413 = &l_52;
            int32_t *l_414 = &g_229;
            int32_t *l_415[8][7] = {{&l_52,&g_196,&g_196,&l_52,&g_196,&g_229,&g_196},{&l_52,&g_196,&g_196,&l_52,&g_196,&g_229,&g_196},{&l_52,&g_196,&g_196,&g_196,&l_45,&l_52,&l_45},{&g_196,&g_229,&g_229,&g_196,&l_45,&l_52,&l_45},{&g_196,&g_229,&g_229,&g_196,&l_45,&l_52,&l_45},{&g_196,&g_229,&g_229,&g_196,&l_45,&l_52,&l_45},{&g_196,&g_229,&g_229,&g_196,&l_45,&l_52,&l_45},{&g_196,&g_229,&g_229,&g_196,&l_45,&l_52,&l_45}};
            int i, j;
            --g_424;
        }
    }
    if ((((safe_add_func_uint64_t_u_u((safe_lshift_func_int16_t_s_u(g_180.f1, (safe_mod_func_int8_t_s_s(((((l_417 = (g_166 &= ((l_419 |= (l_433[2] == ((*l_440) = (safe_mul_func_int16_t_s_s((((void*)0 != l_436) != (safe_unary_minus_func_int8_t_s(((((p_21 , (p_21 <= l_420)) , ((((l_439 > 0x2831L) , 0L) , (-4L)) && p_21)) , p_19) > 0xCC7936F8114C7D5ELL)))), 2L))))) || 0x3145L))) , p_21) ^ l_439) , 0x22L), l_420)))), (-1L))) , g_196) , l_441[0][4][5]))
    { /* block id: 181 */
        int32_t l_442 = (-1L);
        int32_t l_475 = 0x62BDA8A6L;
        int32_t l_476 = 1L;
        int32_t l_479 = 0x4A840CECL;
        int32_t l_485 = 1L;
        int32_t l_486 = (-1L);
        struct S0 ** const l_517 = &g_137;
        int16_t *l_540 = &g_33;
        int8_t **l_566 = &g_225;
        struct S0 l_597 = {0x94L,0xA4L};
        int64_t **l_614 = &g_612;
        int64_t ** const l_615 = &g_612;
        uint8_t *l_628 = &g_106.f1;
        int64_t **l_680 = &g_612;
        int8_t ****l_713[2];
        int i;
        for (i = 0; i < 2; i++)
            l_713[i] = &l_436;
        if (l_442)
        { /* block id: 182 */
            int16_t l_484[4];
            int32_t l_541[9];
            int8_t **l_544 = (void*)0;
            int32_t *l_548 = &l_486;
            int i;
            for (i = 0; i < 4; i++)
                l_484[i] = 0x88C5L;
            for (i = 0; i < 9; i++)
                l_541[i] = 0xCC15319EL;
            for (g_196 = 4; (g_196 >= 0); g_196 -= 1)
            { /* block id: 185 */
                int8_t ***l_469 = &l_437;
                int32_t l_474 = 5L;
                int32_t l_477 = (-1L);
                int32_t l_478 = 0x1F9FFE87L;
                int32_t l_480 = 0x48B77A76L;
                int32_t l_481 = 1L;
                int32_t l_482 = 0x3E4131CAL;
                int32_t l_483 = 0x0B2C81C1L;
                struct S0 *l_520[5] = {&g_34,&g_34,&g_34,&g_34,&g_34};
                int i;
                if (l_442)
                    break;
                if (l_416)
                    break;
                for (g_391.f4 = 0; (g_391.f4 <= 1); g_391.f4 += 1)
                { /* block id: 190 */
                    uint16_t *l_448[1][10] = {{&g_227[7][3][0],&g_227[4][2][1],&g_227[7][3][0],&g_227[4][2][1],&g_227[7][3][0],&g_227[4][2][1],&g_227[7][3][0],&g_227[4][2][1],&g_227[7][3][0],&g_227[4][2][1]}};
                    uint16_t **l_449 = &l_448[0][8];
                    int32_t l_470 = (-3L);
                    int32_t *l_471 = &l_419;
                    int32_t *l_472 = &l_417;
                    int32_t *l_473[7] = {&l_420,&l_420,&g_4,&l_420,&l_420,&g_4,&l_420};
                    int64_t *l_502 = (void*)0;
                    int64_t **l_501 = &l_502;
                    int i, j;
                    l_417 |= (safe_rshift_func_int8_t_s_s(l_419, 2));
                    (*l_471) = ((((((((*g_241) = l_419) <= (&g_227[2][0][1] == ((*l_449) = l_448[0][4]))) , 0UL) < ((((((-10L) > ((safe_lshift_func_int8_t_s_s((safe_rshift_func_uint16_t_u_u((+(safe_div_func_int64_t_s_s((safe_mod_func_int32_t_s_s(((safe_add_func_int64_t_s_s(((safe_add_func_uint8_t_u_u(((((g_166++) && (((*l_440) = (safe_mul_func_uint8_t_u_u((0L <= ((void*)0 == l_469)), (0xF585L & l_470)))) != 5L)) == p_21) < p_21), (-7L))) | p_21), 0xE1C05A39AEACB07ALL)) || g_194), 4294967287UL)), p_19))), 10)), 0)) != (-7L))) ^ l_470) & l_442) == 65534UL) & (*g_47))) > l_442) , p_21) & p_21);
                    (*l_471) = (*g_412);
                    g_487--;
                    for (g_216.f4 = 0; (g_216.f4 <= 5); g_216.f4 += 1)
                    { /* block id: 201 */
                        int64_t ***l_503 = &l_501;
                        uint64_t *l_504 = &g_295;
                        struct S0 *l_519 = &g_106;
                        int8_t *l_521 = &g_106.f0;
                        int i, j, k;
                        (*l_471) = ((!(safe_mod_func_uint8_t_u_u((safe_add_func_int16_t_s_s(0xB31AL, (safe_mul_func_uint16_t_u_u((0x412E1913624698ECLL != (g_227[(g_216.f4 + 1)][(g_196 + 4)][g_391.f4] && g_216.f5)), ((safe_rshift_func_uint16_t_u_s(0xBB9CL, 13)) | 0x5D76L))))), p_19))) <= ((safe_div_func_uint64_t_u_u(((*l_504) = ((((*l_503) = l_501) != (void*)0) , 1UL)), 0xC8B719433418E9AFLL)) == 0x1CC9L));
                        (*l_472) |= (((safe_lshift_func_int8_t_s_u((5L == ((safe_mul_func_int8_t_s_s(0x9BL, (safe_mul_func_int16_t_s_s((*p_20), (safe_add_func_uint8_t_u_u(((safe_div_func_int64_t_s_s(0L, (safe_add_func_uint16_t_u_u((l_517 != (void*)0), 0xE2FFL)))) != (((*g_225) &= (safe_unary_minus_func_int8_t_s(((l_519 = ((*l_517) = (*l_517))) != l_520[0])))) , p_19)), 0UL)))))) >= g_227[(g_216.f4 + 1)][(g_196 + 4)][g_391.f4])), (*g_241))) , l_521) == (void*)0);
                        (*l_472) |= ((*l_471) = (g_522 < (!(0xF44EBC241BF66CF3LL && (safe_sub_func_uint8_t_u_u(((&g_194 != l_58) < ((safe_add_func_uint8_t_u_u((safe_add_func_uint8_t_u_u(0x6DL, (((g_227[g_196][g_196][g_391.f4] = (l_484[0] > 7UL)) , (((*l_504) = (safe_mul_func_int16_t_s_s((safe_mod_func_int8_t_s_s((*g_225), 1L)), 65535UL))) ^ g_33)) < p_19))), (-9L))) == p_19)), (*g_241)))))));
                    }
                }
            }
            (*g_412) |= p_19;
            (*l_548) |= (safe_div_func_int32_t_s_s((safe_rshift_func_int16_t_s_u((2UL < l_421), (safe_sub_func_uint64_t_u_u((l_541[1] &= (l_540 != l_32)), (+((((+((p_21 , (((*l_436) == l_544) | g_216.f0)) == (safe_mod_func_uint8_t_u_u(0xEEL, l_479)))) | (*p_20)) , g_124) && l_484[0])))))), l_547[7]));
        }
        else
        { /* block id: 219 */
            int8_t l_578 = 0xC4L;
            int64_t ***l_613 = (void*)0;
            int32_t *l_619[1];
            int8_t *** const *l_672 = &l_436;
            int8_t *** const ** const l_671 = &l_672;
            int32_t l_719 = 1L;
            int i;
            for (i = 0; i < 1; i++)
                l_619[i] = (void*)0;
            for (g_48 = 0; (g_48 >= (-6)); g_48--)
            { /* block id: 222 */
                int16_t l_579[4] = {(-1L),(-1L),(-1L),(-1L)};
                int32_t l_592 = 0x9E5E4C15L;
                int i;
                for (l_421 = (-1); (l_421 < 16); l_421++)
                { /* block id: 225 */
                    int32_t *l_553 = &l_475;
                    uint16_t *l_577[3];
                    int32_t l_591 = 0L;
                    uint32_t l_593 = 0xDD7AFA0DL;
                    int i;
                    for (i = 0; i < 3; i++)
                        l_577[i] = &g_227[1][2][0];
                    (*l_553) = 0x5BDA19C8L;
                    if ((safe_add_func_int16_t_s_s((safe_rshift_func_uint16_t_u_u(((safe_sub_func_uint8_t_u_u(((safe_mul_func_uint32_t_u_u(l_433[2], ((void*)0 != &g_355))) > (safe_rshift_func_int8_t_s_u(((0xCDL != 1L) <= (safe_sub_func_uint64_t_u_u((l_566 == ((safe_lshift_func_uint16_t_u_s((safe_lshift_func_int16_t_s_u(((((*g_158) , ((((g_227[6][7][0] = ((safe_lshift_func_uint8_t_u_u((safe_rshift_func_int16_t_s_u((g_180.f2 && ((p_19 >= p_21) != 0xDB2AL)), 13)), 0)) > 0xCEE79E77L)) , 0UL) < 0xEEE0C199E58C16ABLL) != l_578)) & g_133) > g_216.f6), 1)), 2)) , l_566)), g_166))), 3))), p_21)) > 0L), p_21)), l_579[2])))
                    { /* block id: 228 */
                        struct S0 l_580 = {-7L,0x72L};
                        return l_580;
                    }
                    else
                    { /* block id: 230 */
                        int32_t *l_583 = &l_419;
                        int32_t *l_584 = &l_417;
                        int32_t *l_585 = &l_479;
                        int32_t *l_586 = &g_196;
                        int32_t *l_587 = &l_419;
                        int32_t *l_588 = &l_419;
                        int32_t *l_589[9] = {&l_476,&l_420,&l_476,&l_476,&l_420,&l_476,&l_476,&l_420,&l_476};
                        int8_t l_590 = 0x9FL;
                        int i;
                        (*l_553) |= (safe_rshift_func_uint16_t_u_s(p_21, 14));
                        l_593++;
                        return (*g_158);
                    }
                }
                for (g_106.f0 = 5; (g_106.f0 >= 1); g_106.f0 -= 1)
                { /* block id: 238 */
                    struct S0 l_596 = {0xC9L,255UL};
                    for (l_486 = 1; (l_486 >= 0); l_486 -= 1)
                    { /* block id: 241 */
                        return l_596;
                    }
                    l_597 = (*l_59);
                    (*g_598) = &g_3;
                    if (p_19)
                        break;
                    for (g_92 = 4; (g_92 >= 0); g_92 -= 1)
                    { /* block id: 249 */
                        (*l_59) = (*l_59);
                    }
                }
            }
lbl_694:
            l_479 &= (p_21 > (safe_unary_minus_func_int16_t_s((((safe_mod_func_int64_t_s_s(0xFA6E6C67ADB3B678LL, ((safe_lshift_func_int16_t_s_u((((*l_440) = ((((g_605 , (g_606 , l_59)) != &g_106) & ((((((safe_rshift_func_int16_t_s_s((safe_add_func_int64_t_s_s((((((l_614 = g_611[1]) != l_615) != (!(safe_mul_func_uint8_t_u_u(l_404, (*g_241))))) ^ p_21) < 0x2780L), g_391.f0)), l_419)) , l_442) >= 0x5C9A7E76L) | (-1L)) > l_439) || 1UL)) != p_21)) | p_19), p_21)) , (*g_612)))) <= p_21) , 0x7A30L))));
            for (g_291 = 0; (g_291 >= 29); ++g_291)
            { /* block id: 259 */
                uint16_t *l_629 = &g_227[3][8][1];
                uint64_t *l_635 = &g_295;
                int32_t l_638 = 0xF7F0DF6CL;
                int8_t *****l_670 = &g_355;
                int8_t **l_682 = &g_225;
                int32_t l_683 = (-2L);
                int32_t l_684[7];
                uint32_t *l_721 = &l_547[7];
                uint32_t **l_720 = &l_721;
                int i;
                for (i = 0; i < 7; i++)
                    l_684[i] = 0xD0D1A3F0L;
                if (p_21)
                    break;
                if ((safe_add_func_uint64_t_u_u((safe_sub_func_int16_t_s_s((g_180.f4 || p_19), (safe_sub_func_int32_t_s_s(p_21, (g_216.f4 < ((*l_629) ^= (l_628 == l_628))))))), (l_476 = (safe_mul_func_int16_t_s_s((safe_div_func_uint8_t_u_u(p_19, ((+((++(*l_635)) < ((p_19 & l_441[0][4][5]) >= p_21))) , 0x5BL))), l_638))))))
                { /* block id: 264 */
                    struct S0 **l_650 = &l_59;
                    int32_t l_653 = 0x91B0269BL;
                    uint16_t *l_660 = (void*)0;
                    uint16_t *l_661[4];
                    int64_t ***l_681 = &g_611[1];
                    int32_t l_685 = 0L;
                    uint32_t l_686 = 4294967292UL;
                    int i;
                    for (i = 0; i < 4; i++)
                        l_661[i] = (void*)0;
                    g_229 ^= (l_653 = (l_420 = (safe_div_func_uint16_t_u_u(p_21, (safe_mul_func_int8_t_s_s((((safe_rshift_func_uint16_t_u_u((((65531UL | (safe_mod_func_int32_t_s_s((+0xCF681C85L), 4294967289UL))) != ((*p_20) ^ l_476)) != (safe_div_func_uint8_t_u_u(((g_651 = l_650) != (g_605 , l_650)), 0x9FL))), l_479)) >= l_652) || 1UL), 0x7CL))))));
                    l_653 ^= ((safe_lshift_func_int8_t_s_u((p_19 || (safe_mul_func_uint16_t_u_u((g_295 , (g_662 = (++(*l_629)))), (safe_rshift_func_uint8_t_u_u((((safe_unary_minus_func_uint16_t_u(((((((safe_rshift_func_int16_t_s_u((l_597.f0 < p_21), g_216.f6)) & (safe_sub_func_int32_t_s_s(((l_670 = &g_355) != l_671), (((safe_mul_func_int16_t_s_s((safe_add_func_int8_t_s_s(((((((*l_540) |= (safe_div_func_int32_t_s_s((g_679 != ((*l_681) = l_680)), g_391.f0))) != g_196) & 0xA1E0L) , (*l_436)) != l_682), (*g_225))), (-1L))) && 18446744073709551606UL) ^ 0xC05D758F81571B87LL)))) | 1L) , 0xCE8B7AC933F3A96ELL) | 6UL) ^ (*p_20)))) == (-1L)) > p_21), l_652))))), 0)) || 65533UL);
                    ++l_686;
                    if (p_21)
                        continue;
                }
                else
                { /* block id: 277 */
                    int32_t l_693 = 0L;
                    for (l_683 = (-12); (l_683 != 6); l_683 = safe_add_func_uint16_t_u_u(l_683, 6))
                    { /* block id: 280 */
                        int64_t ** const *l_692 = &g_611[1];
                        int64_t ** const **l_691 = &l_692;
                        (*l_691) = (void*)0;
                        if (l_693)
                            break;
                        if (g_487)
                            goto lbl_694;
                    }
                }
                (*g_47) &= (safe_add_func_uint32_t_u_u(p_21, l_439));
                l_417 = ((safe_mod_func_uint16_t_u_u(((safe_sub_func_int16_t_s_s((safe_mul_func_int16_t_s_s((+((((safe_lshift_func_uint16_t_u_u((((*l_440) = (safe_lshift_func_int8_t_s_u(p_19, 7))) < (((~(*g_241)) == ((((**l_615) &= (0x1CA03301A8139390LL & ((((safe_rshift_func_int16_t_s_u((safe_add_func_int64_t_s_s((((((g_606.f2 && (((*l_671) = (*l_670)) != l_713[1])) || (+(&g_662 != ((*l_720) = func_85(((safe_sub_func_uint16_t_u_u((safe_lshift_func_uint8_t_u_u(((l_475 ^ ((**l_566) = (p_19 ^ 0xFF209D1550489350LL))) > 0x3AL), 2)), l_719)) , 0x2DL), g_605.f4))))) , p_21) != 0UL) , l_638), g_216.f4)), 2)) ^ 255UL) > (-7L)) , 0x86EB0705AA67E3D0LL))) , g_216.f3) <= p_19)) & p_21)), 9)) == l_419) != g_227[1][5][0]) > 0L)), g_216.f6)), (*p_20))) ^ 0xE0816CDAL), 0xEB6DL)) != g_106.f1);
            }
            return (*l_59);
        }
        return (*l_59);
    }
    else
    { /* block id: 297 */
        uint64_t *l_726[3];
        int32_t l_727 = 0xCBE53F5EL;
        int32_t *l_733 = &l_417;
        int32_t **l_732[8][8] = {{&l_733,&l_733,&l_733,&l_733,&l_733,&l_733,&l_733,(void*)0},{&l_733,&l_733,&l_733,(void*)0,&l_733,&l_733,&l_733,&l_733},{(void*)0,&l_733,&l_733,&l_733,&l_733,&l_733,&l_733,&l_733},{&l_733,&l_733,&l_733,(void*)0,&l_733,&l_733,&l_733,(void*)0},{(void*)0,&l_733,(void*)0,&l_733,&l_733,&l_733,&l_733,&l_733},{&l_733,&l_733,&l_733,&l_733,&l_733,&l_733,&l_733,(void*)0},{&l_733,&l_733,&l_733,(void*)0,&l_733,&l_733,&l_733,&l_733},{(void*)0,&l_733,&l_733,&l_733,&l_733,&l_733,&l_733,&l_733}};
        int i, j;
        for (i = 0; i < 3; i++)
            l_726[i] = &g_295;
        g_412 = func_85((safe_div_func_uint8_t_u_u(((l_421 = ((((*g_225) >= ((safe_rshift_func_uint8_t_u_s(((l_727 ^= p_21) <= (-1L)), 6)) <= (0x4FBBF288D6D0DACDLL ^ (g_728 , (safe_rshift_func_int8_t_s_u(((void*)0 == l_731), 0)))))) == 0xAB1D74DFL) > (-1L))) , l_727), p_19)), (*g_225));
        l_735 = (g_734[0][6] = (void*)0);
    }
    (*g_764) = func_85((*g_241), (safe_rshift_func_uint16_t_u_s((safe_unary_minus_func_int64_t_s(((*g_612) = p_19))), (g_605.f1 , (safe_rshift_func_int8_t_s_s((safe_add_func_uint16_t_u_u(((!((*p_20) != (safe_rshift_func_int16_t_s_u((g_728.f0 ^ ((safe_div_func_uint16_t_u_u(l_748[6], (safe_rshift_func_int16_t_s_u((((safe_div_func_int64_t_s_s(((safe_add_func_int16_t_s_s((0xC07AL >= (safe_mod_func_uint64_t_u_u((!(p_21 < (safe_mul_func_uint8_t_u_u((((safe_mul_func_uint8_t_u_u((1L != p_19), p_21)) >= (*g_241)) || g_34.f1), l_419)))), l_748[6]))), 0xC36DL)) & l_441[5][2][5]), l_762)) == 0xC7L) && 1L), p_19)))) & g_522)), g_391.f6)))) , g_487), g_391.f6)), p_21))))));
    for (l_417 = (-22); (l_417 >= 29); l_417 = safe_add_func_int64_t_s_s(l_417, 2))
    { /* block id: 308 */
        uint32_t l_776 = 18446744073709551615UL;
        int16_t l_831 = 0x8B67L;
        int32_t l_834[8][9][1] = {{{(-5L)},{(-4L)},{0x8EEB93EEL},{0x87DDA4E1L},{0x637AF0FDL},{9L},{0L},{(-4L)},{(-10L)}},{{0xF5F4CE0EL},{0xF5F4CE0EL},{(-10L)},{(-4L)},{0L},{9L},{0x637AF0FDL},{0x87DDA4E1L},{0x8EEB93EEL}},{{(-4L)},{(-5L)},{(-1L)},{0xF5F4CE0EL},{(-5L)},{7L},{0L},{0x87DDA4E1L},{(-7L)}},{{0x87DDA4E1L},{0L},{7L},{(-5L)},{0xF5F4CE0EL},{(-1L)},{(-5L)},{(-4L)},{0x8EEB93EEL}},{{0x87DDA4E1L},{0x637AF0FDL},{9L},{0L},{(-4L)},{(-10L)},{0xF5F4CE0EL},{0xF5F4CE0EL},{(-10L)}},{{(-4L)},{0L},{9L},{0x637AF0FDL},{0x87DDA4E1L},{0x8EEB93EEL},{(-4L)},{(-5L)},{0L}},{{0xD57EB234L},{9L},{1L},{(-7L)},{0x4F558D61L},{0x193117B6L},{0x4F558D61L},{(-7L)},{1L}},{{9L},{0xD57EB234L},{0L},{9L},{(-10L)},{9L},{0x4F558D61L},{0L},{0L}}};
        struct S0 l_863 = {0L,0xBDL};
        int8_t l_899 = 0L;
        uint16_t *l_924 = &g_227[1][3][0];
        int32_t l_1073 = (-4L);
        uint64_t l_1077 = 0xAF7A053883156EFDLL;
        int64_t *l_1109 = &l_439;
        uint64_t l_1138 = 18446744073709551612UL;
        uint32_t *l_1164 = &l_547[7];
        int i, j, k;
        (*g_769) ^= (safe_lshift_func_uint16_t_u_u(p_21, 15));
        for (g_728.f0 = 0; (g_728.f0 < (-3)); g_728.f0 = safe_sub_func_uint8_t_u_u(g_728.f0, 1))
        { /* block id: 312 */
            int8_t ****l_778 = &l_436;
            int32_t l_785 = 2L;
            int32_t l_835 = (-1L);
            int32_t l_837 = 1L;
            struct S1 *l_844[4] = {&g_391,&g_391,&g_391,&g_391};
            int32_t l_852 = 0xDC757893L;
            int32_t l_853 = 0xB2CA0A1BL;
            int32_t l_855 = (-6L);
            struct S0 l_904 = {0L,4UL};
            int8_t **l_911[2];
            uint32_t **l_917[6][6][7] = {{{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440}},{{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440}},{{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440}},{{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440}},{{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440}},{{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440},{&l_440,&l_440,&l_440,&l_440,&l_440,&l_440,&l_440}}};
            int64_t ***l_956 = &g_611[1];
            uint8_t *l_972 = &g_106.f1;
            const int8_t *l_1052[5][8][1] = {{{(void*)0},{&g_847[1].f4},{&g_728.f0},{&g_391.f4},{&g_728.f4},{&g_849.f0},{&g_216.f0},{&g_849.f0}},{{&g_728.f4},{&g_391.f4},{&g_728.f0},{&g_847[1].f4},{(void*)0},{(void*)0},{(void*)0},{&g_847[1].f4}},{{&g_728.f0},{&g_391.f4},{&g_728.f4},{&g_849.f0},{&g_216.f0},{&g_849.f0},{&g_728.f4},{&g_391.f4}},{{&g_728.f0},{&g_847[1].f4},{(void*)0},{(void*)0},{(void*)0},{&g_847[1].f4},{&g_728.f0},{&g_391.f4}},{{&g_728.f4},{&g_849.f0},{&g_216.f0},{&g_849.f0},{&g_728.f4},{&g_391.f4},{&g_728.f0},{&g_847[1].f4}}};
            const int8_t **l_1051[6][2] = {{&l_1052[2][2][0],&l_1052[2][2][0]},{&l_1052[2][2][0],&l_1052[2][2][0]},{&l_1052[2][2][0],&l_1052[2][2][0]},{&l_1052[2][2][0],&l_1052[2][2][0]},{&l_1052[2][2][0],&l_1052[2][2][0]},{&l_1052[2][2][0],&l_1052[2][2][0]}};
            uint32_t * const *l_1107 = &l_440;
            uint8_t l_1165 = 0UL;
            uint64_t *l_1176 = &l_1034;
            int i, j, k;
            for (i = 0; i < 2; i++)
                l_911[i] = &g_225;
        }
        return (*l_59);
    }
    return (*g_158);
}


/* ------------------------------------------ */
/* 
 * reads : g_34 g_41 g_3
 * writes: g_34 g_41 g_3
 */
static int32_t  func_30(int16_t * const  p_31)
{ /* block id: 11 */
    struct S0 l_35 = {0xB9L,0xBAL};
    struct S0 *l_36 = (void*)0;
    struct S0 *l_37[6][7] = {{&g_34,&g_34,&l_35,&l_35,&g_34,&l_35,&g_34},{&g_34,&g_34,&g_34,&g_34,&g_34,&g_34,&l_35},{&g_34,&g_34,&g_34,&l_35,&g_34,&g_34,&l_35},{&l_35,&g_34,&g_34,&g_34,&g_34,&g_34,&l_35},{&l_35,&g_34,&g_34,&l_35,&g_34,&l_35,&g_34},{&g_34,&l_35,&l_35,&g_34,&g_34,&g_34,&g_34}};
    struct S0 l_38[7][5] = {{{0xC3L,0xC7L},{0xC8L,255UL},{0xC3L,0xC7L},{0xB0L,255UL},{-2L,0xFCL}},{{0x27L,9UL},{-10L,0x25L},{-10L,0x25L},{0x27L,9UL},{-10L,0x25L}},{{-2L,0xFCL},{0xC8L,255UL},{-2L,0xFCL},{0xB0L,255UL},{0xC3L,0xC7L}},{{0L,0x64L},{-10L,0x25L},{0L,0x64L},{0L,0x64L},{-10L,0x25L}},{{0xC3L,0xC7L},{-1L,0x1DL},{0xA6L,0xE2L},{0xB0L,255UL},{0xA6L,0xE2L}},{{-10L,0x25L},{-10L,0x25L},{0x27L,9UL},{-10L,0x25L},{-10L,0x25L}},{{0xA6L,0xE2L},{0xB0L,255UL},{0xA6L,0xE2L},{-1L,0x1DL},{0xC3L,0xC7L}}};
    int32_t l_39 = (-3L);
    int32_t *l_40[1][3];
    int i, j;
    for (i = 0; i < 1; i++)
    {
        for (j = 0; j < 3; j++)
            l_40[i][j] = &l_39;
    }
    g_34 = (l_38[1][2] = (g_34 , l_35));
    g_41++;
    g_3 &= g_34.f0;
    return g_41;
}


/* ------------------------------------------ */
/* 
 * reads : g_33 g_180.f7
 * writes: g_33
 */
static uint32_t  func_55(const uint8_t * p_56, struct S0 * p_57)
{ /* block id: 22 */
    int32_t l_60[2][5][4] = {{{(-1L),0x35B2DFF5L,0x35B2DFF5L,(-1L)},{1L,0x35B2DFF5L,(-6L),(-1L)},{(-1L),0x35B2DFF5L,0x35B2DFF5L,(-1L)},{1L,0x35B2DFF5L,(-6L),(-1L)},{(-1L),0x35B2DFF5L,0x35B2DFF5L,(-1L)}},{{1L,0x35B2DFF5L,(-6L),(-1L)},{(-1L),0x35B2DFF5L,0x35B2DFF5L,(-1L)},{1L,0x35B2DFF5L,(-6L),(-1L)},{(-1L),0x35B2DFF5L,0x35B2DFF5L,(-1L)},{1L,0x35B2DFF5L,(-6L),(-1L)}}};
    int8_t *l_72 = (void*)0;
    const struct S0 *l_105 = &g_106;
    uint8_t l_107 = 0x07L;
    int32_t *l_250[5];
    struct S0 **l_374 = &g_158;
    int8_t ***l_378 = (void*)0;
    int64_t *l_394 = &g_92;
    int i, j, k;
    for (i = 0; i < 5; i++)
        l_250[i] = &g_48;
    for (g_33 = 1; (g_33 >= 0); g_33 -= 1)
    { /* block id: 25 */
        int64_t l_79 = 0L;
        int32_t l_80 = 1L;
        uint8_t *l_81 = (void*)0;
        uint8_t *l_82 = &g_34.f1;
        int64_t *l_90 = (void*)0;
        int64_t *l_91 = &g_92;
        int32_t *l_141[1][1][4] = {{{&g_4,&g_4,&g_4,&g_4}}};
        int32_t **l_140 = &l_141[0][0][2];
        int32_t *l_142 = &g_4;
        uint8_t *l_145 = (void*)0;
        uint8_t *l_146 = &l_107;
        int8_t **l_224[5];
        uint16_t *l_226 = &g_227[6][7][0];
        int32_t *l_228 = &g_229;
        int32_t l_264[4];
        uint16_t l_293 = 65529UL;
        int8_t l_336 = 0x6FL;
        int i, j, k;
        for (i = 0; i < 5; i++)
            l_224[i] = (void*)0;
        for (i = 0; i < 4; i++)
            l_264[i] = 1L;
    }
    return g_180.f7;
}


/* ------------------------------------------ */
/* 
 * reads : g_157 g_106.f1 g_34.f1 g_12 g_180 g_4 g_33 g_196 g_216 g_137 g_106 g_34.f0 g_124 g_48
 * writes: g_137 g_158 g_106.f1 g_34.f1 g_164 g_48 g_166 g_194 g_196 g_216.f4
 */
static int8_t * func_73(int16_t  p_74, uint8_t * p_75, uint8_t * p_76)
{ /* block id: 56 */
    int32_t *l_147 = (void*)0;
    struct S0 *l_150 = &g_106;
    int64_t l_161[4] = {0x1C8DEFA47E73AB66LL,0x1C8DEFA47E73AB66LL,0x1C8DEFA47E73AB66LL,0x1C8DEFA47E73AB66LL};
    const uint8_t l_189 = 0xF1L;
    int16_t l_191 = 0x723FL;
    int32_t *l_222 = &g_196;
    int8_t *l_223 = &g_106.f0;
    int i;
    l_147 = &g_48;
    for (p_74 = 21; (p_74 <= (-26)); --p_74)
    { /* block id: 60 */
        struct S0 **l_151 = (void*)0;
        struct S0 **l_152 = &l_150;
        struct S0 **l_153 = &g_137;
        struct S0 *l_155 = &g_34;
        struct S0 **l_154 = &l_155;
        int8_t l_190 = 0L;
        int32_t l_192 = 0x769B8DE4L;
        (*g_157) = ((*l_154) = ((*l_153) = ((*l_152) = l_150)));
        for (g_106.f1 = (-12); (g_106.f1 != 48); ++g_106.f1)
        { /* block id: 67 */
            int32_t l_200[2];
            uint8_t *l_211 = &g_34.f1;
            int8_t *l_220 = &g_216.f4;
            int32_t *l_221 = &l_200[1];
            int i;
            for (i = 0; i < 2; i++)
                l_200[i] = (-1L);
            for (g_34.f1 = 0; (g_34.f1 <= 3); g_34.f1 += 1)
            { /* block id: 70 */
                uint32_t *l_165[9][9][3] = {{{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,(void*)0},{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,&g_166}},{{&g_166,&g_166,(void*)0},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166}},{{&g_166,&g_166,(void*)0},{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,(void*)0},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166}},{{&g_166,&g_166,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,(void*)0},{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166}},{{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,&g_166},{&g_166,&g_166,(void*)0},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,(void*)0},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166}},{{&g_166,(void*)0,(void*)0},{&g_166,(void*)0,&g_166},{(void*)0,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{(void*)0,(void*)0,&g_166}},{{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,(void*)0},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,(void*)0,(void*)0},{&g_166,(void*)0,&g_166},{(void*)0,&g_166,&g_166}},{{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{(void*)0,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,(void*)0,&g_166}},{{&g_166,&g_166,(void*)0},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,(void*)0,(void*)0},{&g_166,(void*)0,&g_166},{(void*)0,&g_166,&g_166},{&g_166,(void*)0,&g_166},{&g_166,&g_166,&g_166},{&g_166,(void*)0,&g_166}}};
                uint8_t *l_193 = &g_194;
                int32_t *l_195[3];
                int i, j, k;
                for (i = 0; i < 3; i++)
                    l_195[i] = &g_196;
                g_196 ^= (safe_add_func_uint32_t_u_u(((*l_147) = (0x61D1B06CL <= (g_164 = l_161[g_34.f1]))), (safe_add_func_uint16_t_u_u((safe_sub_func_int16_t_s_s((-1L), (safe_lshift_func_uint16_t_u_s((g_12 , (+p_74)), (safe_div_func_int16_t_s_s((safe_rshift_func_int8_t_s_s((safe_mod_func_int8_t_s_s((p_74 <= (g_180 , (g_166 = 0xED81A4CDL))), ((*l_193) = ((l_192 &= ((safe_lshift_func_uint8_t_u_u(((safe_mul_func_uint8_t_u_u(((safe_rshift_func_uint8_t_u_s((((safe_sub_func_int32_t_s_s(((l_189 , l_190) >= 0UL), l_191)) >= g_4) > 0xF0L), p_74)) >= g_33), 0x43L)) >= 0xECL), 7)) && l_161[g_34.f1])) || 0x18C20807L)))), 7)), p_74)))))), 0xB92EL))));
            }
            l_200[1] = ((*l_147) = ((safe_rshift_func_uint8_t_u_s((~((l_200[1] , (((safe_unary_minus_func_uint8_t_u(((((safe_sub_func_int64_t_s_s((safe_add_func_int32_t_s_s(((((safe_lshift_func_uint8_t_u_s((+(g_216.f4 = ((safe_lshift_func_int8_t_s_u(g_4, ((((((l_190 , p_74) & (((*l_211)++) , (safe_lshift_func_uint8_t_u_u((g_216 , (((*g_137) , 0xACL) <= (safe_unary_minus_func_int8_t_s((l_200[1] > p_74))))), 5)))) <= p_74) > 0x4D51499A76E9993CLL) <= l_190) >= p_74))) ^ 0UL))), p_74)) , g_180.f5) & g_216.f0) && 0x2A6E03DA2C960B14LL), 4294967293UL)), p_74)) , p_74) != g_4) || l_192))) & (-1L)) != 0UL)) & g_34.f0)), l_190)) & 2UL));
            (*l_221) = ((safe_add_func_uint8_t_u_u(g_124, ((*l_220) |= 0xB9L))) , ((*l_147) = p_74));
        }
    }
    (*l_222) &= ((*l_147) & 0L);
    return l_223;
}


/* ------------------------------------------ */
/* 
 * reads :
 * writes: g_47
 */
static uint8_t  func_83(const int64_t  p_84)
{ /* block id: 52 */
    int32_t *l_144 = (void*)0;
    int32_t **l_143[5] = {&l_144,&l_144,&l_144,&l_144,&l_144};
    int i;
    g_47 = (void*)0;
    return p_84;
}


/* ------------------------------------------ */
/* 
 * reads :
 * writes:
 */
static int32_t * func_85(const uint8_t  p_86, int8_t  p_87)
{ /* block id: 49 */
    int32_t *l_139 = &g_4;
    return l_139;
}


/* ------------------------------------------ */
/* 
 * reads : g_47 g_106.f1 g_12 g_123 g_3 g_48 g_4 g_134 g_106.f0
 * writes: g_48 g_106.f1 g_133 g_134 g_137
 */
static uint16_t  func_94(int16_t  p_95, int8_t * p_96, int8_t  p_97, const struct S0 * p_98, int16_t  p_99)
{ /* block id: 29 */
    int32_t *l_110[6][2] = {{&g_48,&g_48},{&g_48,&g_48},{&g_48,&g_48},{&g_48,&g_48},{&g_48,&g_48},{&g_48,&g_48}};
    struct S0 *l_135 = &g_106;
    struct S0 **l_138 = &g_137;
    int i, j;
    (*g_47) = (safe_mod_func_int16_t_s_s(0xAEB3L, p_97));
    for (g_106.f1 = 0; (g_106.f1 != 28); g_106.f1++)
    { /* block id: 33 */
        return g_12;
    }
    for (p_99 = 0; (p_99 < 2); ++p_99)
    { /* block id: 38 */
        uint32_t l_126 = 0UL;
        const uint64_t *l_130 = &g_41;
        for (g_106.f1 = (-27); (g_106.f1 > 36); g_106.f1++)
        { /* block id: 41 */
            int32_t l_122 = (-1L);
            uint64_t *l_125[9] = {&g_41,&g_41,&g_41,&g_41,&g_41,&g_41,&g_41,&g_41,&g_41};
            struct S0 l_129 = {0xFFL,254UL};
            int i;
            g_134 ^= (safe_unary_minus_func_uint8_t_u(((((g_133 = ((safe_sub_func_uint64_t_u_u((l_126 = ((safe_lshift_func_uint8_t_u_u((g_106.f1 <= l_122), 0)) , ((void*)0 == g_123[0][1]))), 0xCC8AA1209A562138LL)) , (safe_mod_func_int64_t_s_s(((l_125[1] == (l_129 , l_130)) <= (safe_mul_func_int16_t_s_s(g_12, 1UL))), g_3)))) || g_48) , l_126) == g_4)));
        }
    }
    (*l_138) = l_135;
    return g_106.f0;
}




/* ---------------------------------------- */
int main (int argc, char* argv[])
{
    int i, j, k;
    int print_hash_value = 0;
    if (argc == 2 && strcmp(argv[1], "1") == 0) print_hash_value = 1;
    platform_main_begin();
    crc32_gentab();
    func_1();
    transparent_crc(g_3, "g_3", print_hash_value);
    transparent_crc(g_4, "g_4", print_hash_value);
    transparent_crc(g_12, "g_12", print_hash_value);
    transparent_crc(g_33, "g_33", print_hash_value);
    transparent_crc(g_34.f0, "g_34.f0", print_hash_value);
    transparent_crc(g_34.f1, "g_34.f1", print_hash_value);
    transparent_crc(g_41, "g_41", print_hash_value);
    transparent_crc(g_48, "g_48", print_hash_value);
    transparent_crc(g_92, "g_92", print_hash_value);
    transparent_crc(g_106.f0, "g_106.f0", print_hash_value);
    transparent_crc(g_106.f1, "g_106.f1", print_hash_value);
    transparent_crc(g_124, "g_124", print_hash_value);
    transparent_crc(g_133, "g_133", print_hash_value);
    transparent_crc(g_134, "g_134", print_hash_value);
    transparent_crc(g_164, "g_164", print_hash_value);
    transparent_crc(g_166, "g_166", print_hash_value);
    transparent_crc(g_180.f0, "g_180.f0", print_hash_value);
    transparent_crc(g_180.f1, "g_180.f1", print_hash_value);
    transparent_crc(g_180.f2, "g_180.f2", print_hash_value);
    transparent_crc(g_180.f3, "g_180.f3", print_hash_value);
    transparent_crc(g_180.f4, "g_180.f4", print_hash_value);
    transparent_crc(g_180.f5, "g_180.f5", print_hash_value);
    transparent_crc(g_180.f6, "g_180.f6", print_hash_value);
    transparent_crc(g_180.f7, "g_180.f7", print_hash_value);
    transparent_crc(g_180.f8, "g_180.f8", print_hash_value);
    transparent_crc(g_194, "g_194", print_hash_value);
    transparent_crc(g_196, "g_196", print_hash_value);
    transparent_crc(g_216.f0, "g_216.f0", print_hash_value);
    transparent_crc(g_216.f1, "g_216.f1", print_hash_value);
    transparent_crc(g_216.f2, "g_216.f2", print_hash_value);
    transparent_crc(g_216.f3, "g_216.f3", print_hash_value);
    transparent_crc(g_216.f4, "g_216.f4", print_hash_value);
    transparent_crc(g_216.f5, "g_216.f5", print_hash_value);
    transparent_crc(g_216.f6, "g_216.f6", print_hash_value);
    transparent_crc(g_216.f7, "g_216.f7", print_hash_value);
    transparent_crc(g_216.f8, "g_216.f8", print_hash_value);
    for (i = 0; i < 9; i++)
    {
        for (j = 0; j < 10; j++)
        {
            for (k = 0; k < 2; k++)
            {
                transparent_crc(g_227[i][j][k], "g_227[i][j][k]", print_hash_value);
                if (print_hash_value) printf("index = [%d][%d][%d]\n", i, j, k);

            }
        }
    }
    transparent_crc(g_229, "g_229", print_hash_value);
    transparent_crc(g_291, "g_291", print_hash_value);
    transparent_crc(g_295, "g_295", print_hash_value);
    transparent_crc(g_332.f0, "g_332.f0", print_hash_value);
    transparent_crc(g_332.f1, "g_332.f1", print_hash_value);
    transparent_crc(g_332.f2, "g_332.f2", print_hash_value);
    transparent_crc(g_332.f3, "g_332.f3", print_hash_value);
    transparent_crc(g_332.f4, "g_332.f4", print_hash_value);
    transparent_crc(g_332.f5, "g_332.f5", print_hash_value);
    transparent_crc(g_332.f6, "g_332.f6", print_hash_value);
    transparent_crc(g_332.f7, "g_332.f7", print_hash_value);
    transparent_crc(g_332.f8, "g_332.f8", print_hash_value);
    transparent_crc(g_391.f0, "g_391.f0", print_hash_value);
    transparent_crc(g_391.f1, "g_391.f1", print_hash_value);
    transparent_crc(g_391.f2, "g_391.f2", print_hash_value);
    transparent_crc(g_391.f3, "g_391.f3", print_hash_value);
    transparent_crc(g_391.f4, "g_391.f4", print_hash_value);
    transparent_crc(g_391.f5, "g_391.f5", print_hash_value);
    transparent_crc(g_391.f6, "g_391.f6", print_hash_value);
    transparent_crc(g_391.f7, "g_391.f7", print_hash_value);
    transparent_crc(g_391.f8, "g_391.f8", print_hash_value);
    transparent_crc(g_424, "g_424", print_hash_value);
    transparent_crc(g_487, "g_487", print_hash_value);
    transparent_crc(g_522, "g_522", print_hash_value);
    transparent_crc(g_605.f0, "g_605.f0", print_hash_value);
    transparent_crc(g_605.f1, "g_605.f1", print_hash_value);
    transparent_crc(g_605.f2, "g_605.f2", print_hash_value);
    transparent_crc(g_605.f3, "g_605.f3", print_hash_value);
    transparent_crc(g_605.f4, "g_605.f4", print_hash_value);
    transparent_crc(g_605.f5, "g_605.f5", print_hash_value);
    transparent_crc(g_605.f6, "g_605.f6", print_hash_value);
    transparent_crc(g_605.f7, "g_605.f7", print_hash_value);
    transparent_crc(g_605.f8, "g_605.f8", print_hash_value);
    transparent_crc(g_606.f0, "g_606.f0", print_hash_value);
    transparent_crc(g_606.f1, "g_606.f1", print_hash_value);
    transparent_crc(g_606.f2, "g_606.f2", print_hash_value);
    transparent_crc(g_606.f3, "g_606.f3", print_hash_value);
    transparent_crc(g_606.f4, "g_606.f4", print_hash_value);
    transparent_crc(g_606.f5, "g_606.f5", print_hash_value);
    transparent_crc(g_606.f6, "g_606.f6", print_hash_value);
    transparent_crc(g_606.f7, "g_606.f7", print_hash_value);
    transparent_crc(g_606.f8, "g_606.f8", print_hash_value);
    transparent_crc(g_662, "g_662", print_hash_value);
    transparent_crc(g_728.f0, "g_728.f0", print_hash_value);
    transparent_crc(g_728.f1, "g_728.f1", print_hash_value);
    transparent_crc(g_728.f2, "g_728.f2", print_hash_value);
    transparent_crc(g_728.f3, "g_728.f3", print_hash_value);
    transparent_crc(g_728.f4, "g_728.f4", print_hash_value);
    transparent_crc(g_728.f5, "g_728.f5", print_hash_value);
    transparent_crc(g_728.f6, "g_728.f6", print_hash_value);
    transparent_crc(g_728.f7, "g_728.f7", print_hash_value);
    transparent_crc(g_728.f8, "g_728.f8", print_hash_value);
    transparent_crc(g_817, "g_817", print_hash_value);
    for (i = 0; i < 10; i++)
    {
        transparent_crc(g_847[i].f0, "g_847[i].f0", print_hash_value);
        transparent_crc(g_847[i].f1, "g_847[i].f1", print_hash_value);
        transparent_crc(g_847[i].f2, "g_847[i].f2", print_hash_value);
        transparent_crc(g_847[i].f3, "g_847[i].f3", print_hash_value);
        transparent_crc(g_847[i].f4, "g_847[i].f4", print_hash_value);
        transparent_crc(g_847[i].f5, "g_847[i].f5", print_hash_value);
        transparent_crc(g_847[i].f6, "g_847[i].f6", print_hash_value);
        transparent_crc(g_847[i].f7, "g_847[i].f7", print_hash_value);
        transparent_crc(g_847[i].f8, "g_847[i].f8", print_hash_value);
        if (print_hash_value) printf("index = [%d]\n", i);

    }
    transparent_crc(g_849.f0, "g_849.f0", print_hash_value);
    transparent_crc(g_849.f1, "g_849.f1", print_hash_value);
    transparent_crc(g_849.f2, "g_849.f2", print_hash_value);
    transparent_crc(g_849.f3, "g_849.f3", print_hash_value);
    transparent_crc(g_849.f4, "g_849.f4", print_hash_value);
    transparent_crc(g_849.f5, "g_849.f5", print_hash_value);
    transparent_crc(g_849.f6, "g_849.f6", print_hash_value);
    transparent_crc(g_849.f7, "g_849.f7", print_hash_value);
    transparent_crc(g_849.f8, "g_849.f8", print_hash_value);
    transparent_crc(g_856, "g_856", print_hash_value);
    transparent_crc(g_900, "g_900", print_hash_value);
    transparent_crc(g_901, "g_901", print_hash_value);
    for (i = 0; i < 10; i++)
    {
        for (j = 0; j < 10; j++)
        {
            transparent_crc(g_925[i][j], "g_925[i][j]", print_hash_value);
            if (print_hash_value) printf("index = [%d][%d]\n", i, j);

        }
    }
    transparent_crc(g_1076, "g_1076", print_hash_value);
    transparent_crc(g_1120.f0, "g_1120.f0", print_hash_value);
    transparent_crc(g_1120.f1, "g_1120.f1", print_hash_value);
    transparent_crc(g_1120.f2, "g_1120.f2", print_hash_value);
    transparent_crc(g_1120.f3, "g_1120.f3", print_hash_value);
    transparent_crc(g_1120.f4, "g_1120.f4", print_hash_value);
    transparent_crc(g_1120.f5, "g_1120.f5", print_hash_value);
    transparent_crc(g_1120.f6, "g_1120.f6", print_hash_value);
    transparent_crc(g_1120.f7, "g_1120.f7", print_hash_value);
    transparent_crc(g_1120.f8, "g_1120.f8", print_hash_value);
    for (i = 0; i < 4; i++)
    {
        for (j = 0; j < 2; j++)
        {
            for (k = 0; k < 3; k++)
            {
                transparent_crc(g_1257[i][j][k].f0, "g_1257[i][j][k].f0", print_hash_value);
                transparent_crc(g_1257[i][j][k].f1, "g_1257[i][j][k].f1", print_hash_value);
                transparent_crc(g_1257[i][j][k].f2, "g_1257[i][j][k].f2", print_hash_value);
                transparent_crc(g_1257[i][j][k].f3, "g_1257[i][j][k].f3", print_hash_value);
                transparent_crc(g_1257[i][j][k].f4, "g_1257[i][j][k].f4", print_hash_value);
                transparent_crc(g_1257[i][j][k].f5, "g_1257[i][j][k].f5", print_hash_value);
                transparent_crc(g_1257[i][j][k].f6, "g_1257[i][j][k].f6", print_hash_value);
                transparent_crc(g_1257[i][j][k].f7, "g_1257[i][j][k].f7", print_hash_value);
                transparent_crc(g_1257[i][j][k].f8, "g_1257[i][j][k].f8", print_hash_value);
                if (print_hash_value) printf("index = [%d][%d][%d]\n", i, j, k);

            }
        }
    }
    transparent_crc(g_1278.f0, "g_1278.f0", print_hash_value);
    transparent_crc(g_1278.f1, "g_1278.f1", print_hash_value);
    transparent_crc(g_1278.f2, "g_1278.f2", print_hash_value);
    transparent_crc(g_1278.f3, "g_1278.f3", print_hash_value);
    transparent_crc(g_1278.f4, "g_1278.f4", print_hash_value);
    transparent_crc(g_1278.f5, "g_1278.f5", print_hash_value);
    transparent_crc(g_1278.f6, "g_1278.f6", print_hash_value);
    transparent_crc(g_1278.f7, "g_1278.f7", print_hash_value);
    transparent_crc(g_1278.f8, "g_1278.f8", print_hash_value);
    transparent_crc(g_1289, "g_1289", print_hash_value);
    transparent_crc(g_1481, "g_1481", print_hash_value);
    transparent_crc(g_1536.f0, "g_1536.f0", print_hash_value);
    transparent_crc(g_1536.f1, "g_1536.f1", print_hash_value);
    transparent_crc(g_1552.f0, "g_1552.f0", print_hash_value);
    transparent_crc(g_1552.f1, "g_1552.f1", print_hash_value);
    transparent_crc(g_1552.f2, "g_1552.f2", print_hash_value);
    transparent_crc(g_1552.f3, "g_1552.f3", print_hash_value);
    transparent_crc(g_1552.f4, "g_1552.f4", print_hash_value);
    transparent_crc(g_1552.f5, "g_1552.f5", print_hash_value);
    transparent_crc(g_1552.f6, "g_1552.f6", print_hash_value);
    transparent_crc(g_1552.f7, "g_1552.f7", print_hash_value);
    transparent_crc(g_1552.f8, "g_1552.f8", print_hash_value);
    for (i = 0; i < 4; i++)
    {
        for (j = 0; j < 8; j++)
        {
            for (k = 0; k < 3; k++)
            {
                transparent_crc(g_1567[i][j][k].f0, "g_1567[i][j][k].f0", print_hash_value);
                transparent_crc(g_1567[i][j][k].f1, "g_1567[i][j][k].f1", print_hash_value);
                transparent_crc(g_1567[i][j][k].f2, "g_1567[i][j][k].f2", print_hash_value);
                transparent_crc(g_1567[i][j][k].f3, "g_1567[i][j][k].f3", print_hash_value);
                transparent_crc(g_1567[i][j][k].f4, "g_1567[i][j][k].f4", print_hash_value);
                transparent_crc(g_1567[i][j][k].f5, "g_1567[i][j][k].f5", print_hash_value);
                transparent_crc(g_1567[i][j][k].f6, "g_1567[i][j][k].f6", print_hash_value);
                transparent_crc(g_1567[i][j][k].f7, "g_1567[i][j][k].f7", print_hash_value);
                transparent_crc(g_1567[i][j][k].f8, "g_1567[i][j][k].f8", print_hash_value);
                if (print_hash_value) printf("index = [%d][%d][%d]\n", i, j, k);

            }
        }
    }
    transparent_crc(g_1598.f0, "g_1598.f0", print_hash_value);
    transparent_crc(g_1598.f1, "g_1598.f1", print_hash_value);
    transparent_crc(g_1598.f2, "g_1598.f2", print_hash_value);
    transparent_crc(g_1598.f3, "g_1598.f3", print_hash_value);
    transparent_crc(g_1598.f4, "g_1598.f4", print_hash_value);
    transparent_crc(g_1598.f5, "g_1598.f5", print_hash_value);
    transparent_crc(g_1598.f6, "g_1598.f6", print_hash_value);
    transparent_crc(g_1598.f7, "g_1598.f7", print_hash_value);
    transparent_crc(g_1598.f8, "g_1598.f8", print_hash_value);
    for (i = 0; i < 1; i++)
    {
        transparent_crc(g_1620[i], "g_1620[i]", print_hash_value);
        if (print_hash_value) printf("index = [%d]\n", i);

    }
    transparent_crc(g_1631, "g_1631", print_hash_value);
    transparent_crc(g_1640.f0, "g_1640.f0", print_hash_value);
    transparent_crc(g_1640.f1, "g_1640.f1", print_hash_value);
    transparent_crc(g_1640.f2, "g_1640.f2", print_hash_value);
    transparent_crc(g_1640.f3, "g_1640.f3", print_hash_value);
    transparent_crc(g_1640.f4, "g_1640.f4", print_hash_value);
    transparent_crc(g_1640.f5, "g_1640.f5", print_hash_value);
    transparent_crc(g_1640.f6, "g_1640.f6", print_hash_value);
    transparent_crc(g_1640.f7, "g_1640.f7", print_hash_value);
    transparent_crc(g_1640.f8, "g_1640.f8", print_hash_value);
    transparent_crc(g_1672, "g_1672", print_hash_value);
    for (i = 0; i < 7; i++)
    {
        for (j = 0; j < 4; j++)
        {
            transparent_crc(g_1727[i][j], "g_1727[i][j]", print_hash_value);
            if (print_hash_value) printf("index = [%d][%d]\n", i, j);

        }
    }
    transparent_crc(g_1728, "g_1728", print_hash_value);
    transparent_crc(g_1775, "g_1775", print_hash_value);
    transparent_crc(g_1782.f0, "g_1782.f0", print_hash_value);
    transparent_crc(g_1782.f1, "g_1782.f1", print_hash_value);
    transparent_crc(g_1879.f0, "g_1879.f0", print_hash_value);
    transparent_crc(g_1879.f1, "g_1879.f1", print_hash_value);
    transparent_crc(g_1879.f2, "g_1879.f2", print_hash_value);
    transparent_crc(g_1879.f3, "g_1879.f3", print_hash_value);
    transparent_crc(g_1879.f4, "g_1879.f4", print_hash_value);
    transparent_crc(g_1879.f5, "g_1879.f5", print_hash_value);
    transparent_crc(g_1879.f6, "g_1879.f6", print_hash_value);
    transparent_crc(g_1879.f7, "g_1879.f7", print_hash_value);
    transparent_crc(g_1879.f8, "g_1879.f8", print_hash_value);
    platform_main_end(crc32_context ^ 0xFFFFFFFFUL, print_hash_value);
    return 0;
}

/************************ statistics *************************
XXX max struct depth: 1
breakdown:
   depth: 0, occurrence: 408
   depth: 1, occurrence: 38
XXX total union variables: 0

XXX non-zero bitfields defined in structs: 0
XXX zero bitfields defined in structs: 0
XXX const bitfields defined in structs: 0
XXX volatile bitfields defined in structs: 0
XXX structs with bitfields in the program: 0
breakdown:
XXX full-bitfields structs in the program: 0
breakdown:
XXX times a bitfields struct's address is taken: 0
XXX times a bitfields struct on LHS: 0
XXX times a bitfields struct on RHS: 0
XXX times a single bitfield on LHS: 0
XXX times a single bitfield on RHS: 0

XXX max expression depth: 42
breakdown:
   depth: 1, occurrence: 190
   depth: 2, occurrence: 49
   depth: 3, occurrence: 2
   depth: 4, occurrence: 3
   depth: 5, occurrence: 2
   depth: 6, occurrence: 1
   depth: 7, occurrence: 1
   depth: 8, occurrence: 1
   depth: 9, occurrence: 1
   depth: 11, occurrence: 1
   depth: 12, occurrence: 1
   depth: 14, occurrence: 1
   depth: 15, occurrence: 3
   depth: 16, occurrence: 1
   depth: 17, occurrence: 3
   depth: 18, occurrence: 2
   depth: 19, occurrence: 1
   depth: 20, occurrence: 1
   depth: 21, occurrence: 1
   depth: 23, occurrence: 1
   depth: 24, occurrence: 1
   depth: 26, occurrence: 1
   depth: 27, occurrence: 3
   depth: 28, occurrence: 1
   depth: 29, occurrence: 4
   depth: 31, occurrence: 2
   depth: 33, occurrence: 3
   depth: 34, occurrence: 2
   depth: 36, occurrence: 1
   depth: 42, occurrence: 1

XXX total number of pointers: 445

XXX times a variable address is taken: 941
XXX times a pointer is dereferenced on RHS: 203
breakdown:
   depth: 1, occurrence: 178
   depth: 2, occurrence: 24
   depth: 3, occurrence: 1
XXX times a pointer is dereferenced on LHS: 266
breakdown:
   depth: 1, occurrence: 256
   depth: 2, occurrence: 8
   depth: 3, occurrence: 2
XXX times a pointer is compared with null: 39
XXX times a pointer is compared with address of another variable: 10
XXX times a pointer is compared with another pointer: 6
XXX times a pointer is qualified to be dereferenced: 4847

XXX max dereference level: 5
breakdown:
   level: 0, occurrence: 0
   level: 1, occurrence: 992
   level: 2, occurrence: 90
   level: 3, occurrence: 11
   level: 4, occurrence: 13
   level: 5, occurrence: 1
XXX number of pointers point to pointers: 179
XXX number of pointers point to scalars: 240
XXX number of pointers point to structs: 26
XXX percent of pointers has null in alias set: 27
XXX average alias set size: 1.38

XXX times a non-volatile is read: 1345
XXX times a non-volatile is write: 737
XXX times a volatile is read: 112
XXX    times read thru a pointer: 19
XXX times a volatile is write: 36
XXX    times written thru a pointer: 1
XXX times a volatile is available for access: 3.78e+03
XXX percentage of non-volatile access: 93.4

XXX forward jumps: 0
XXX backward jumps: 3

XXX stmts: 195
XXX max block depth: 5
breakdown:
   depth: 0, occurrence: 32
   depth: 1, occurrence: 23
   depth: 2, occurrence: 19
   depth: 3, occurrence: 24
   depth: 4, occurrence: 45
   depth: 5, occurrence: 52

XXX percentage a fresh-made variable is used: 17.9
XXX percentage an existing variable is used: 82.1
********************* end of statistics **********************/

