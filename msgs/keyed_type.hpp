#pragma once
// A participant holds one type object per type, shared by all its endpoints. fastddsgen's
// getKey() serialises the key into a buffer (and an MD5 state) inside that object, so two robots
// of one swarm-node process writing the same keyed topic at once could key one robot's sample
// with the other's id. A writer's history then held an instance it does not own; with
// max_instances 1, every later write of its own robot was refused (return code 10, "timeout"),
// and the world declared that robot dead at tick 0 (1 packed run in 8, docs/decisions.md).
#include <fastdds/rtps/common/InstanceHandle.h>

#include <mutex>

namespace swarm::dds {

/// fastddsgen's type `PubSub`, whose key computation may be called from several threads.
template <class PubSub> class KeyLocked : public PubSub {
public:
    bool getKey(void* data, eprosima::fastrtps::rtps::InstanceHandle_t* handle, bool force_md5 = false) override
    {
        std::lock_guard lock(m_key_mutex);
        return PubSub::getKey(data, handle, force_md5);
    }

private:
    std::mutex m_key_mutex;
};

} // namespace swarm::dds
