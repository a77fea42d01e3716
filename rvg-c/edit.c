/*
** edit.c -- placeholder, replaced below.
*/
#include "shell.h"
int rvg_shell_edit(const rvg_options *o) { (void)o; return 0; }
