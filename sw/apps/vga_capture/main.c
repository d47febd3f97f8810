/* A capture firmware built for one camera: it programs the VDMA for 640x480
 * from its own constants instead of reading the platform's camera (as every
 * real app does, bsp/platform.h). Run on a camera of another size it shows
 * what the platform does with a firmware built for the wrong size: the
 * VDMA's SOF/EOL early/late bits and ErrIrq, and, with
 * platform.vdma.stop_on_geometry_error (the default), a run that ends
 * naming both sizes. Prints VDMASR at the first interrupt. */
#include <stdint.h>
#include <stdio.h>

#include "gic.h"
#include "memory_map.h"
#include "needs.h"
#include "platform.h"
#include "vdma.h"
#include "vdma/regs.h"

SLAMVP_NEEDS("vdma");

#define BUILT_FOR_WIDTH 640u /* deliberately fixed: the point of this app */
#define BUILT_FOR_HEIGHT 480u

static volatile uint32_t first_status;
static volatile int interrupted;

static void on_vdma(unsigned id) {
  (void)id;
  const uint32_t status = vdma_s2mm_status();
  vdma_s2mm_clear(status & VDMA_SR_W1C_BITS);
  if (!interrupted) first_status = status;
  interrupted = 1;
}

int main(void) {
  static uint32_t buffer;
  buffer = platform_alloc(BUILT_FOR_WIDTH * BUILT_FOR_HEIGHT, 4096, "a frame buffer");
  gic_init();
  gic_register(SLAMVP_IRQ_VDMA, on_vdma, 0x80);
  gic_enable(SLAMVP_IRQ_VDMA);
  irq_enable();
  vdma_reset();
  const struct vdma_s2mm_config config = {
      &buffer, 1, BUILT_FOR_WIDTH, BUILT_FOR_HEIGHT, BUILT_FOR_WIDTH, 1, 1, 1};
  vdma_s2mm_start(&config);
  wait_for_interrupt_flag(&interrupted, 1000000u);
  vdma_s2mm_stop();
  const uint32_t s = first_status;
  printf("vga_capture: VDMASR=0x%08x%s%s%s%s%s\n", (unsigned)s,
         (s & VDMA_SR_ERR_IRQ) ? " ErrIrq" : "", (s & VDMA_SR_SOF_EARLY) ? " SOFEarly" : "",
         (s & VDMA_SR_EOL_EARLY) ? " EOLEarly" : "", (s & VDMA_SR_SOF_LATE) ? " SOFLate" : "",
         (s & VDMA_SR_EOL_LATE) ? " EOLLate" : "");
  return (s & VDMA_SR_ERROR_BITS) ? 1 : 0;
}
