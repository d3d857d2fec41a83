/* hd_mujoco_model.h - the hoist's bodies as a MuJoCo model, built in memory. */
#ifndef HD_MUJOCO_MODEL_H
#define HD_MUJOCO_MODEL_H

#include <mujoco/mujoco.h>

#include "hd_backend.h"

#define HD_MJ_MAX_BODIES 8

/* Builds the model of n bodies (slide joints along x and z, a hinge about the normal of the
 * plane, each only where the body's mask frees it; gravity off) from MJCF text in a virtual
 * file system, so no file is written. dof[i][k] is the MuJoCo degree of freedom of our
 * degree of freedom k (0 x, 1 z, 2 rotation) of body i, or -1 when locked; mj_body[i] its
 * MuJoCo body id. NULL with a message in err on failure. */
mjModel *hd_mj_build(const hd_body_desc *bodies, int n, int dof[][3], int *mj_body, char *err, int errlen);

#endif
