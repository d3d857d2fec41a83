#include "hd_mujoco_model.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char file_name[] = "hoistdyn_bodies.xml";

/* MJCF of the bodies. The hinge axis is -y: with x lateral and z up, a positive rotation
 * about -y turns x towards z, our counter-clockwise. A body that cannot rotate gets any
 * positive inertia; one with no free degree of freedom is welded (no joint). */
static int write_mjcf(const hd_body_desc *b, int n, char *xml, size_t len)
{
    size_t k = 0;
#define PUT(...)                                                            \
    do {                                                                    \
        int w_ = snprintf(xml + k, len - k, __VA_ARGS__);                   \
        if (w_ < 0 || (size_t)w_ >= len - k) return -1;                     \
        k += (size_t)w_;                                                    \
    } while (0)
    PUT("<mujoco model=\"hoistdyn\">\n <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n"
        " <option gravity=\"0 0 0\" timestep=\"0.001\" integrator=\"Euler\"/>\n <worldbody>\n");
    for (int i = 0; i < n; i++) {
        double I = (b[i].dofs & HD_DOF_ROT) ? b[i].inertia : b[i].mass;
        PUT("  <body name=\"b%d\" pos=\"0 0 0\">\n", i);
        if (b[i].dofs & HD_DOF_X) PUT("   <joint name=\"b%dx\" type=\"slide\" axis=\"1 0 0\" limited=\"false\"/>\n", i);
        if (b[i].dofs & HD_DOF_Z) PUT("   <joint name=\"b%dz\" type=\"slide\" axis=\"0 0 1\" limited=\"false\"/>\n", i);
        if (b[i].dofs & HD_DOF_ROT) PUT("   <joint name=\"b%dr\" type=\"hinge\" axis=\"0 -1 0\" limited=\"false\"/>\n", i);
        PUT("   <inertial pos=\"0 0 0\" mass=\"%.17g\" diaginertia=\"%.17g %.17g %.17g\"/>\n  </body>\n", b[i].mass, I, I, I);
    }
    PUT(" </worldbody>\n</mujoco>\n");
#undef PUT
    return (int)k;
}

mjModel *hd_mj_build(const hd_body_desc *bodies, int n, int dof[][3], int *mj_body, char *err, int errlen)
{
    char *xml = malloc(8192);
    mjVFS *vfs = malloc(sizeof *vfs); /* MuJoCo's VFS is a few megabytes: not on the stack */
    mjModel *m = NULL;
    int size = xml ? write_mjcf(bodies, n, xml, 8192) : -1;
    if (!xml || !vfs || size < 0) {
        snprintf(err, (size_t)errlen, "out of memory for the MuJoCo model");
    } else {
        mj_defaultVFS(vfs);
        int f = mj_makeEmptyFileVFS(vfs, file_name, size) == 0 ? mj_findFileVFS(vfs, file_name) : -1;
        if (f < 0) {
            snprintf(err, (size_t)errlen, "MuJoCo: cannot make the model's in-memory file");
        } else {
            memcpy(vfs->filedata[f], xml, (size_t)size);
            char msg[1000] = "";
            m = mj_loadXML(file_name, vfs, msg, sizeof msg);
            if (!m) snprintf(err, (size_t)errlen, "MuJoCo rejected the model: %s", msg);
        }
        mj_deleteVFS(vfs);
    }
    free(vfs);
    free(xml);
    if (!m) return NULL;
    static const char axis[3] = {'x', 'z', 'r'};
    for (int i = 0; i < n; i++) {
        char name[16];
        snprintf(name, sizeof name, "b%d", i);
        mj_body[i] = mj_name2id(m, mjOBJ_BODY, name);
        for (int k = 0; k < 3; k++) {
            snprintf(name, sizeof name, "b%d%c", i, axis[k]);
            int j = mj_name2id(m, mjOBJ_JOINT, name);
            dof[i][k] = j < 0 ? -1 : m->jnt_dofadr[j];
        }
    }
    return m;
}
