/* commands.h - the subcommands of the hoistdyn program. */
#ifndef COMMANDS_H
#define COMMANDS_H

int cmd_run(int argc, char **argv);
int cmd_modes(int argc, char **argv);
int cmd_backends(int argc, char **argv);
int cmd_compare(int argc, char **argv);
int cmd_analyze(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_conformance(int argc, char **argv);

#endif
