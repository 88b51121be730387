#include "node/drive/robot_driver.hpp"

#include "node/robot/event_log.hpp"

namespace swarm::node {

namespace {

LineFile open_log(const RobotFiles& files)
{
    if (files.restart_store_bytes)
        return LineFile(files.event_log, "event log", LineFile::Append{});
    return LineFile(files.event_log, "event log");
}

} // namespace

RobotDriver::RobotDriver(robot::RobotNode& robot, const RobotFiles& files)
    : m_robot(robot), m_log(open_log(files)),
      m_store(files.block_store, files.owner, files.restart_store_bytes.value_or(0)),
      // A restarted robot's restored blocks are the store's records.
      m_stored(files.restart_store_bytes ? robot.chain().tree().accepted().size() : 0)
{
}

void RobotDriver::write(const std::string& line)
{
    if (!line.empty())
        m_log.line(line);
}

robot::RobotStep RobotDriver::tick(const SensorReadings& readings, std::vector<sync::ChainMessage> arrived,
                                   const std::vector<std::string>& before, const std::vector<std::string>& after)
{
    for (const auto& line : before)
        write(line);
    auto step = m_robot.step(readings, std::move(arrived));
    write(step.event_line);
    for (const auto& line : after)
        write(line);
    m_log.flush(); // the tick's lines, whole, in one write: a kill -9 leaves whole lines only
    const auto& tree = m_robot.chain().tree();
    const auto& accepted = tree.accepted();
    for (; m_stored < accepted.size(); ++m_stored)
        m_store.append(*tree.find(accepted[m_stored]));
    m_store.flush();
    return step;
}

void RobotDriver::finish(Tick last)
{
    write(robot::final_line(last, m_robot.chain()));
    m_log.close();
    m_store.close();
}

} // namespace swarm::node
