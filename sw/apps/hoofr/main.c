/* The HOOFR front end (seed 000) per frame: keypoints (the HOOFR extractor
 * IP or the CPU), matching against the previous frame (the HOOFR matcher IP
 * or the CPU), the threshold and ratio test in software, and the matches
 * reported, as software.mapping.{hoofr_extract,hoofr_match} say.
 *
 * Extraction and matching are sw/pipeline/hoofr_pipeline.h's (shared with
 * the frontend app): both paths take the same settings (the extractor's
 * registers, reset to the scenario's ips.hoofr_extract, and sim control's
 * software.hoofr); the VDMA writes every frame into a ring of eight buffers
 * (at 720p the CPU takes up to three frame periods to extract one); hw
 * extraction processes every frame (a missed list ends the run), sw
 * extraction the newest frame the VDMA has written, the ones in between
 * reported as skipped (matching is against the last frame processed). The
 * frame size and the grid are the platform's; every buffer is sized from
 * them and from max_keypoints. Runs until the platform stops it. */
#include <stdint.h>
#include <stdio.h>

#include "gic.h"
#include "hoofr_match_sw.h"
#include "hoofr_pipeline.h"
#include "needs.h"

SLAMVP_NEEDS("vdma");
SLAMVP_NEEDS("hoofr_extract"); /* its registers hold the settings of both paths */
SLAMVP_NEEDS_WHEN("dma", "hoofr_extract", "hw");
SLAMVP_NEEDS_WHEN("hoofr_match", "hoofr_match", "hw");

#define FRAME_BUFFERS 8u

static struct hoofr_pipeline pipeline;

int main(void) {
  struct hoofr_pipeline* p = &pipeline;
  hoofr_pipeline_init(p, "hoofr", FRAME_BUFFERS, 1);
  const struct hoofr_extract_config* c = &p->config;
  printf(
      "hoofr: extraction on the %s, matching on the %s; %ux%u cells, threshold %u, top-%u, "
      "max %u keypoints; matches at distance <= %u and < %u%% of the second best\n",
      p->extract_sw ? "CPU" : "IP", p->match_sw ? "CPU" : "IP", c->cells_x, c->cells_y,
      c->threshold, c->top_k, c->max_keypoints, p->max_distance, p->ratio_percent);
  uint32_t indexes[2];
  for (unsigned i = 0; i < 2; ++i)
    indexes[i] = platform_alloc((p->cells + 1) * 2u, 64, "a cell index");
  irq_enable();
  hoofr_pipeline_start(p);

  struct hoofr_match_table previous = {0, 0, 0};
  for (;;) {
    const struct hoofr_frame f = hoofr_pipeline_extract(p);
    const uint32_t index = indexes[p->processed % 2];
    if (hoofr_cell_index((const struct hoofr_record*)(uintptr_t)f.list, f.count, p->cells,
                         (uint16_t*)(uintptr_t)index) != 0) {
      printf("hoofr: frame %u: the keypoints are not in cell order\n", f.frame);
      return 1;
    }
    const struct hoofr_match_table current = {f.list, index, f.count};
    const unsigned accepted =
        p->processed > 0 ? hoofr_pipeline_match(p, &previous, &current, f.frame, 0) : 0;
    hoofr_pipeline_frame_done(p, f.frame, accepted);
    previous = current;
    printf("frame %u: %u keypoints, %u matches", f.frame, f.count, accepted);
    if (f.dropped) printf(" (%u keypoints dropped)", f.dropped);
    if (p->skipped) printf(", %u frames skipped so far", p->skipped);
    printf("\n");
  }
}
