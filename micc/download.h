/*
** download.h: micc --download PORT, the compiled program into the arm.
**
** Writes every program step into the TeachMover's memory with @QWRITE,
** reads the whole memory back with @QDUMP and compares it word for word,
** so a download either verifiably took or says which step did not.  Uses
** CALC's serial layer (../calc/tm_proto.h), so PORT may be a real serial
** port, a tmsim pty, or anything tm_link accepts.
*/
#ifndef micc_download_h
#define micc_download_h

#include <stddef.h>

#define MICC_EXIT_DOWNLOAD 3    /* compiled, but the download failed */

/* Download the opcode text OPC (N bytes, micc's opcode file: lines
** "step,w0,...,w6") to PORT.  PROGRESS != 0 draws a bar on stderr.
** Returns 0, or -1 with a message in ERR. */
int micc_download(const char *port, const char *opc, size_t n, int progress,
                  char *err, size_t errlen);

#endif
