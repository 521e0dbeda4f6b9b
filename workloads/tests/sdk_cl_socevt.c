/*
 * sdk_cl_socevt.c - SoC events routed to the cluster (sim/soc/soc_event_generator.hpp): the SoC
 * event generator's cluster masks (CL_MASK_MSB 0x1A10600C, 1 = masked, reset all masked) select
 * what is pushed into the cluster's own SoC-event FIFO (cluster event unit + 0x700, 0x10200F00);
 * cluster event 30 (ARCHI_CL_EVT_SOC_EVT) is held while it is not empty.  Cluster core 0 sleeps on
 * event 30 while the FC raises software SoC events 50, 51 (routed to the cluster only) and 52
 * (routed to the FC only); core 0 pops 50 then 51 and finds the FIFO empty; the FC's FIFO holds 52.
 * Expected stdout: sdk_cl_socevt.expected.  Exit status 0.
 */
#include "sdk_soc.h"

#define SOC_EU_CL_MASK_MSB 0x1A10600Cu
#define CL_SOC_FIFO 0x10200F00u /* cluster event unit global + 0x700 */
#define CL_EVT_SOC 30u

static volatile uint32_t popped[3] GAP8_L1_BSS;
static volatile uint32_t woke GAP8_L1_BSS;

static int on_cluster(void *arg)
{
    (void)arg;
    woke = gap8_evt_wait_clear(1u << CL_EVT_SOC);
    for (unsigned i = 0; i < 3; i++)
        popped[i] = gap8_read32(CL_SOC_FIFO);
    return 0;
}

int main(void)
{
    CHECK(REG(SOC_EU_CL_MASK_MSB) == 0xFFFFFFFFu, 1); /* reset: nothing goes to the cluster */
    REG(SOC_EU_CL_MASK_MSB) = ~((1u << (50 - 32)) | (1u << (51 - 32)));
    REG(SOC_EU_FC_MASK_MSB) = (1u << (50 - 32)) | (1u << (51 - 32)); /* the FC gets only 52 */

    gap8_cluster_start(1);
    gap8_cluster_call_async(on_cluster, 0);
    for (volatile int i = 0; i < 2000; i++) /* core 0 falls asleep on event 30 */
        ;
    REG(SOC_EU_SW_EVENT) = (1u << 2) | (1u << 3) | (1u << 4); /* SoC events 50, 51, 52 */
    CHECK(gap8_cluster_wait() == 0, 2);

    CHECK(woke == (1u << CL_EVT_SOC), 3);
    printf("cluster core 0 woke on event 30\n");
    CHECK(popped[0] == (0x80000000u | 50) && popped[1] == (0x80000000u | 51) && popped[2] == 0, 4);
    printf("cluster FIFO: 50, 51, then empty\n");
    CHECK(REG(FC_SOC_FIFO) == (0x80000000u | 52) && REG(FC_SOC_FIFO) == 0, 5);
    printf("FC FIFO: 52 only\n");
    return 0;
}
