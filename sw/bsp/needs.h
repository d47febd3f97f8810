/* What a firmware needs of the platform, declared at file scope of its app:
 *
 *   SLAMVP_NEEDS("vdma");                            always
 *   SLAMVP_NEEDS_WHEN("correlator", "correlate", "hw"); when software.mapping.correlate is hw
 *
 * Each declaration is a NUL-terminated record in the ELF section
 * .slamvp.needs, which is not loaded; the platform reads it with the ELF
 * (vp/cpu/elf_image.h) and refuses, before simulating, a scenario whose
 * platform lacks a device the firmware would use, naming both keys. The
 * device names are the scenario's component sections (vdma, dma,
 * fast_brief, correlator); the stages are software.mapping's keys. */
#ifndef SLAMVP_NEEDS_H
#define SLAMVP_NEEDS_H

#if defined(__arm__)
#define SLAMVP_NEEDS_RECORD_(text)                                      \
  __asm__(".pushsection .slamvp.needs,\"\",%progbits\n\t.asciz \"" text \
          "\"\n\t"                                                      \
          ".popsection")
#else /* a host build of the same source: nothing to record */
#define SLAMVP_NEEDS_RECORD_(text) extern int slamvp_needs_host_
#endif

#define SLAMVP_NEEDS(device) SLAMVP_NEEDS_RECORD_(device)
/* Not a need but a declaration: the app reports its poses
 * (SIMCTRL_REPORT_POSE), so the platform writes trajectory.tum and ate.json. */
#define SLAMVP_REPORTS_POSES() SLAMVP_NEEDS_RECORD_("+poses")
/* A declaration too: with camera.delivery: memory the app sends the frame
 * store's frames itself (the VDMA's read channel); a firmware without it
 * waits for a live camera, so the platform refuses that scenario. */
#define SLAMVP_SENDS_STORED_FRAMES() SLAMVP_NEEDS_RECORD_("+frame_store")
#define SLAMVP_NEEDS_WHEN(device, stage, value) SLAMVP_NEEDS_RECORD_(device " " stage "=" value)

#endif
