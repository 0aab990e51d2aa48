/*
 * runwarn.c — the warnings of a run (runwarn.h).
 */
#include "runtime/io/runwarn.h"

#include <stdarg.h>
#include <string.h>

int rwarn_init(rwarn_list *l)
{
    memset(l, 0, sizeof *l);
    if (pthread_mutex_init(&l->lock, NULL) == 0) return 0;
    l->n = -1; /* unusable */
    return -1;
}

void rwarn_free(rwarn_list *l)
{
    if (l && l->n >= 0) pthread_mutex_destroy(&l->lock);
    if (l) l->n = -1;
}

static int find_key(const rwarn_list *l, const char *key)
{
    for (int i = 0; i < l->n; i++)
        if (l->key[i][0] && !strncmp(l->key[i], key, RWARN_KEY - 1)) return i;
    return -1;
}

void rwarn_add(rwarn_list *l, const char *key, const char *fmt, ...)
{
    if (!l || l->n < 0) return;
    char text[RWARN_LEN];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    int keyed = key && *key;
    pthread_mutex_lock(&l->lock);
    int at = keyed ? find_key(l, key) : -1;
    if (at >= 0) {
        l->repeat++;
    } else if (l->n < RWARN_MAX) {
        at = l->n++;
        snprintf(l->key[at], RWARN_KEY, "%s", keyed ? key : "");
    } else {
        l->more++;
    }
    if (at >= 0) memcpy(l->text[at], text, sizeof text);
    pthread_mutex_unlock(&l->lock);
}

int rwarn_count(const rwarn_list *l)
{
    return l && l->n > 0 ? l->n : 0;
}

const char *rwarn_text(const rwarn_list *l, int i)
{
    return i >= 0 && i < rwarn_count(l) ? l->text[i] : "";
}

static void more_text(const rwarn_list *l, char *buf, size_t size)
{
    snprintf(buf, size, "%ld more warning%s left out (only the first %d are kept)", l->more,
             l->more == 1 ? " was" : "s were", RWARN_MAX);
}

void rwarn_write(jw *w, const rwarn_list *l)
{
    jw_array(w, "warnings");
    for (int i = 0; i < rwarn_count(l); i++) jw_string(w, NULL, l->text[i]);
    if (l && l->more > 0) {
        char buf[96];
        more_text(l, buf, sizeof buf);
        jw_string(w, NULL, buf);
    }
    jw_end(w);
}

void rwarn_print(FILE *f, const char *who, const rwarn_list *l)
{
    for (int i = 0; i < rwarn_count(l); i++)
        fprintf(f, "%s%swarning: %s\n", who ? who : "", who ? ": " : "", l->text[i]);
    if (l && l->more > 0) {
        char buf[96];
        more_text(l, buf, sizeof buf);
        fprintf(f, "%s%swarning: %s\n", who ? who : "", who ? ": " : "", buf);
    }
    fflush(f);
}
