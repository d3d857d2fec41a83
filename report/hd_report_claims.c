/* hd_report_claims.c - the claims table of a study (claims.json, written by hd_claims.c). */
#include <stdio.h>
#include <string.h>

#include "hd_html.h"
#include "hd_report_parts.h"

static const char *cls(const char *verdict)
{
    if (!strcmp(verdict, "holds")) return "holds";
    if (!strcmp(verdict, "holds with a condition")) return "cond";
    if (!strcmp(verdict, "does not hold")) return "fails";
    return "na";
}

static const char *s_of(const cJSON *o, const char *k)
{
    const cJSON *it = cJSON_GetObjectItemCaseSensitive(o, k);
    return cJSON_IsString(it) ? it->valuestring : "";
}

hd_status hd_report_claims_section(hd_strbuf *b, const char *path, hd_error *err)
{
    cJSON *doc = hd_read_json(path, err);
    if (!doc) return err->status;
    hd_html_heading(b, 2, "The paper's claims, checked");
    hd_html_para(b, "Each verdict is computed by the program from the measured numbers with the rule shown (docs/studies.md "
                    "explains each); claims.json and claims.csv hold the same table.");
    hd_sb_puts(b, "<table class=\"claims\"><tr><th>claim (figures)</th><th>measured</th><th>verdict</th></tr>\n");
    const cJSON *c;
    cJSON_ArrayForEach(c, cJSON_GetObjectItemCaseSensitive(doc, "claims"))
    {
        hd_sb_puts(b, "<tr><td><b>");
        hd_sb_escape(b, s_of(c, "study"));
        hd_sb_puts(b, "</b> (");
        hd_sb_escape(b, s_of(c, "figures"));
        hd_sb_puts(b, "): ");
        hd_sb_escape(b, s_of(c, "statement"));
        hd_sb_puts(b, "<br><span class=\"small\">Rule: ");
        hd_sb_escape(b, s_of(c, "rule"));
        hd_sb_puts(b, "</span></td><td class=\"small\">");
        const cJSON *m;
        cJSON_ArrayForEach(m, cJSON_GetObjectItemCaseSensitive(c, "measured"))
        {
            const cJSON *v = cJSON_GetObjectItemCaseSensitive(m, "value");
            hd_sb_escape(b, s_of(m, "name"));
            if (cJSON_IsNumber(v)) hd_sb_printf(b, ": %.4g ", v->valuedouble);
            else hd_sb_puts(b, ": n/a ");
            hd_sb_escape(b, s_of(m, "unit"));
            hd_sb_puts(b, "<br>");
        }
        const char *v = s_of(c, "verdict");
        hd_sb_printf(b, "</td><td class=\"%s\"><b>", cls(v));
        hd_sb_escape(b, v);
        hd_sb_puts(b, "</b>");
        const char *cond = s_of(c, "condition");
        if (cond[0]) {
            hd_sb_puts(b, ": ");
            hd_sb_escape(b, cond);
        }
        hd_sb_puts(b, "</td></tr>\n");
    }
    hd_sb_puts(b, "</table>\n");
    cJSON_Delete(doc);
    return HD_OK;
}
