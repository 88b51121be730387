/* swarm-cyclone-reader DOMAIN RUN_ID SECONDS
 * A subscriber built by another DDS implementation (Eclipse Cyclone DDS, Debian's cyclonedds-dev)
 * from msgs/Swarm.idl alone (idlc), reading a live swarm the way README "Reading a swarm from
 * another DDS" says: the topic names, the run's partitions "swarm/<run id>" and
 * "swarm/<run id>/robot/*", reliable QoS, unicast discovery on 127.0.0.1 (CYCLONEDDS_URI).
 * Prints one line per topic: how many samples it read and the fields of the last one it decoded.
 * Exit 0 when every topic gave a sample within SECONDS, 1 otherwise. */
#include "Swarm.h"
#include "dds/dds.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define TOPICS 6
#define BATCH 16

struct topic {
    const char* name;
    const dds_topic_descriptor_t* type;
    int per_robot; /* in a robot's partition */
    dds_entity_t reader;
    long samples;
    char last[256];
};

static void describe(int index, const void* sample, char* out, size_t size)
{
    switch (index) {
    case 0: {
        const swarm_msgs_ClockTick* m = sample;
        snprintf(out, size, "tick %llu sim_time %.1f alive %u", (unsigned long long)m->tick, m->sim_time,
                 (unsigned)m->alive._length);
        break;
    }
    case 1: {
        const swarm_msgs_Sensors* m = sample;
        snprintf(out, size, "robot_id %u tick %llu pose %.3f %.3f", m->robot_id, (unsigned long long)m->tick,
                 m->pose.x, m->pose.y);
        break;
    }
    case 2: {
        const swarm_msgs_Links* m = sample;
        snprintf(out, size, "tick %llu adjacency %u", (unsigned long long)m->tick, (unsigned)m->adjacency._length);
        break;
    }
    case 3: {
        const swarm_msgs_Actuation* m = sample;
        snprintf(out, size, "robot_id %u tick %lld speeds %.3f %.3f", m->robot_id, (long long)m->tick, m->left_speed,
                 m->right_speed);
        break;
    }
    case 4: {
        const swarm_msgs_WorldState* m = sample;
        snprintf(out, size, "tick %llu robots %u fire %.2f %.2f %s", (unsigned long long)m->tick,
                 (unsigned)m->robots._length, m->fire.x, m->fire.y, m->fire.burning ? "burning" : "out");
        break;
    }
    default: {
        const swarm_msgs_ChainMessage* m = sample;
        snprintf(out, size, "sender %u receiver %u kind %u status height %llu blocks %u", m->sender, m->receiver,
                 (unsigned)m->kind, (unsigned long long)m->status.height, (unsigned)m->blocks._length);
        break;
    }
    }
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec / 1e9;
}

int main(int argc, char** argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: swarm-cyclone-reader DOMAIN RUN_ID SECONDS\n");
        return 2;
    }
    const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
    const double seconds = atof(argv[3]);
    char run_partition[128], robot_partition[160];
    snprintf(run_partition, sizeof run_partition, "swarm/%s", argv[2]);
    snprintf(robot_partition, sizeof robot_partition, "swarm/%s/robot/*", argv[2]);

    struct topic topics[TOPICS] = {
        {"swarm/tick", &swarm_msgs_ClockTick_desc, 0, 0, 0, ""},
        {"swarm/sensors", &swarm_msgs_Sensors_desc, 1, 0, 0, ""},
        {"swarm/links", &swarm_msgs_Links_desc, 0, 0, 0, ""},
        {"swarm/actuation", &swarm_msgs_Actuation_desc, 1, 0, 0, ""},
        {"swarm/world", &swarm_msgs_WorldState_desc, 0, 0, 0, ""},
        {"swarm/chain", &swarm_msgs_ChainMessage_desc, 1, 0, 0, ""},
    };
    const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
    if (participant < 0) {
        fprintf(stderr, "swarm-cyclone-reader: dds_create_participant: %s\n", dds_strretcode(-participant));
        return 1;
    }
    dds_entity_t subscribers[2];
    for (int p = 0; p < 2; ++p) {
        dds_qos_t* qos = dds_create_qos();
        dds_qset_partition1(qos, p == 0 ? run_partition : robot_partition);
        subscribers[p] = dds_create_subscriber(participant, qos, NULL);
        dds_delete_qos(qos);
    }
    dds_qos_t* reader_qos = dds_create_qos();
    dds_qset_reliability(reader_qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(reader_qos, DDS_HISTORY_KEEP_LAST, 64);
    for (int i = 0; i < TOPICS; ++i) {
        const dds_entity_t topic = dds_create_topic(participant, topics[i].type, topics[i].name, NULL, NULL);
        topics[i].reader = dds_create_reader(subscribers[topics[i].per_robot], topic, reader_qos, NULL);
        if (topic < 0 || topics[i].reader < 0) {
            fprintf(stderr, "swarm-cyclone-reader: cannot read %s\n", topics[i].name);
            return 1;
        }
    }
    dds_delete_qos(reader_qos);

    const double start = now_s();
    int complete = 0;
    while (!complete && now_s() - start < seconds) {
        complete = 1;
        for (int i = 0; i < TOPICS; ++i) {
            void* samples[BATCH] = {NULL};
            dds_sample_info_t infos[BATCH];
            const int n = dds_take(topics[i].reader, samples, infos, BATCH, BATCH);
            for (int k = 0; k < n; ++k)
                if (infos[k].valid_data) {
                    ++topics[i].samples;
                    describe(i, samples[k], topics[i].last, sizeof topics[i].last);
                }
            if (n > 0)
                dds_return_loan(topics[i].reader, samples, n);
            complete = complete && topics[i].samples >= 5;
        }
        dds_sleepfor(DDS_MSECS(10));
    }
    int every = 1;
    for (int i = 0; i < TOPICS; ++i) {
        printf("%s %ld samples; last: %s\n", topics[i].name, topics[i].samples, topics[i].last);
        every = every && topics[i].samples > 0;
    }
    dds_delete(participant);
    return every ? 0 : 1;
}
