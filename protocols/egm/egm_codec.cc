#include "protocols/egm/egm_codec.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "egm.pb.h"

namespace testbed::protocols::egm {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

void check_size(ByteSpan datagram, const char* what) {
  if (datagram.empty()) throw EgmError(fmt::format("{}: empty datagram", what));
  if (datagram.size() > kMaxDatagramBytes) {
    throw EgmError(fmt::format("{}: {} bytes, more than the {} an EGM message may have", what,
                               datagram.size(), kMaxDatagramBytes));
  }
}

template <class Message>
void parse(Message& m, ByteSpan datagram, const char* what) {
  check_size(datagram, what);
  // Partial parse and our own check of the required fields: ParseFromArray would log each
  // refused datagram to stderr, and a peer sending garbage at 250 Hz must not fill the console.
  if (!m.ParsePartialFromArray(datagram.data(), static_cast<int>(datagram.size()))) {
    throw EgmError(fmt::format("{}: not a protocol buffers {} message ({} bytes)", what, what,
                               datagram.size()));
  }
  if (!m.IsInitialized()) {
    throw EgmError(
        fmt::format("{}: a required field is missing (a state without its value)", what));
  }
}

template <class Message>
Bytes serialize(const Message& m, const char* what) {
  Bytes out(m.ByteSizeLong());
  if (out.size() > kMaxDatagramBytes ||
      !m.SerializeToArray(out.data(), static_cast<int>(out.size()))) {
    throw EgmError(fmt::format("{}: cannot encode ({} bytes)", what, out.size()));
  }
  return out;
}

double finite(double v, const char* what, const char* field) {
  if (!std::isfinite(v)) throw EgmError(fmt::format("{}: {} is not a finite number", what, field));
  return v;
}

Joints joints_rad(const abb::egm::EgmJoints& j, const char* what, const char* field) {
  if (j.joints_size() != kRobotJoints) {
    throw EgmError(fmt::format("{}: {} has {} joints; an EGM robot has {}", what, field,
                               j.joints_size(), kRobotJoints));
  }
  Joints q{};
  for (int i = 0; i < kRobotJoints; ++i) q[i] = finite(j.joints(i), what, field) / kDegPerRad;
  return q;
}

void put_joints_deg(abb::egm::EgmJoints* j, const Joints& q_rad, const char* what) {
  for (double v : q_rad) j->add_joints(finite(v, what, "a joint") * kDegPerRad);
}

void check_header(const abb::egm::EgmHeader& h, abb::egm::EgmHeader::MessageType expected,
                  const char* what) {
  if (h.mtype() != expected) {
    throw EgmError(fmt::format("{}: header message type {} (expected {})", what,
                               static_cast<int>(h.mtype()), static_cast<int>(expected)));
  }
}

}  // namespace

const char* to_string(MotorState s) {
  switch (s) {
    case MotorState::on:
      return "MOTORS_ON";
    case MotorState::off:
      return "MOTORS_OFF";
    default:
      return "MOTORS_UNDEFINED";
  }
}

const char* to_string(MciState s) {
  switch (s) {
    case MciState::error:
      return "MCI_ERROR";
    case MciState::stopped:
      return "MCI_STOPPED";
    case MciState::running:
      return "MCI_RUNNING";
    default:
      return "MCI_UNDEFINED";
  }
}

const char* to_string(RapidState s) {
  switch (s) {
    case RapidState::stopped:
      return "RAPID_STOPPED";
    case RapidState::running:
      return "RAPID_RUNNING";
    default:
      return "RAPID_UNDEFINED";
  }
}

Bytes encode(const RobotMessage& m) {
  constexpr const char* what = "EgmRobot";
  abb::egm::EgmRobot r;
  auto* h = r.mutable_header();
  h->set_seqno(m.seqno);
  h->set_tm(m.tm_ms);
  h->set_mtype(abb::egm::EgmHeader::MSGTYPE_DATA);
  auto* fb = r.mutable_feedback();
  put_joints_deg(fb->mutable_joints(), m.q_rad, what);
  if (m.tcp_position_m) {
    auto* pos = fb->mutable_cartesian()->mutable_pos();
    pos->set_x((*m.tcp_position_m)[0] * 1e3);
    pos->set_y((*m.tcp_position_m)[1] * 1e3);
    pos->set_z((*m.tcp_position_m)[2] * 1e3);
  }
  if (m.tcp_quaternion) {
    auto* q = fb->mutable_cartesian()->mutable_orient();
    q->set_u0((*m.tcp_quaternion)[0]);
    q->set_u1((*m.tcp_quaternion)[1]);
    q->set_u2((*m.tcp_quaternion)[2]);
    q->set_u3((*m.tcp_quaternion)[3]);
  }
  if (m.feedback_time_s) {
    // Seconds since 1970 and microseconds; clamped (a time off the wire can be anything) so
    // the conversion to integers stays defined.
    const double t = std::clamp(finite(*m.feedback_time_s, what, "feedBack.time"), 0.0, 1e15);
    auto sec = static_cast<std::uint64_t>(std::floor(t));
    auto usec = static_cast<std::uint64_t>(std::llround((t - std::floor(t)) * 1e6));
    if (usec >= 1000000) {
      ++sec;
      usec -= 1000000;
    }
    fb->mutable_time()->set_sec(sec);
    fb->mutable_time()->set_usec(usec);
  }
  if (m.planned_q_rad)
    put_joints_deg(r.mutable_planned()->mutable_joints(), *m.planned_q_rad, what);
  r.mutable_motorstate()->set_state(
      static_cast<abb::egm::EgmMotorState::MotorStateType>(m.motor_state));
  r.mutable_mcistate()->set_state(static_cast<abb::egm::EgmMCIState::MCIStateType>(m.mci_state));
  r.set_mciconvergencemet(m.convergence_met);
  r.mutable_rapidexecstate()->set_state(
      static_cast<abb::egm::EgmRapidCtrlExecState::RapidCtrlExecStateType>(m.rapid_state));
  if (m.force || m.force_active) {
    auto* f = r.mutable_measuredforce();
    f->set_fcactive(m.force_active);
    if (m.force) {
      for (double v : *m.force) f->add_force(finite(v, what, "measuredForce"));
    }
  }
  if (m.utilization_percent) r.set_utilizationrate(*m.utilization_percent);
  return serialize(r, what);
}

RobotMessage decode_robot(ByteSpan datagram) {
  constexpr const char* what = "EgmRobot";
  abb::egm::EgmRobot r;
  parse(r, datagram, what);
  if (!r.has_header()) throw EgmError("EgmRobot: no header");
  check_header(r.header(), abb::egm::EgmHeader::MSGTYPE_DATA, what);
  if (!r.has_feedback() || !r.feedback().has_joints()) {
    throw EgmError(
        "EgmRobot: no feedBack joints (is the RAPID program in joint mode, "
        "EGMSetupUC \\Joint?)");
  }
  RobotMessage m;
  m.seqno = r.header().seqno();
  m.tm_ms = r.header().tm();
  m.q_rad = joints_rad(r.feedback().joints(), what, "feedBack.joints");
  if (r.feedback().has_time()) {
    m.feedback_time_s = static_cast<double>(r.feedback().time().sec()) +
                        static_cast<double>(r.feedback().time().usec()) * 1e-6;
  }
  if (r.feedback().has_cartesian()) {
    const auto& c = r.feedback().cartesian();
    if (c.has_pos()) {
      m.tcp_position_m = {finite(c.pos().x(), what, "feedBack.cartesian.pos") * 1e-3,
                          finite(c.pos().y(), what, "feedBack.cartesian.pos") * 1e-3,
                          finite(c.pos().z(), what, "feedBack.cartesian.pos") * 1e-3};
    }
    if (c.has_orient()) {
      m.tcp_quaternion = {finite(c.orient().u0(), what, "feedBack.cartesian.orient"),
                          finite(c.orient().u1(), what, "feedBack.cartesian.orient"),
                          finite(c.orient().u2(), what, "feedBack.cartesian.orient"),
                          finite(c.orient().u3(), what, "feedBack.cartesian.orient")};
    }
  }
  if (r.has_planned() && r.planned().has_joints()) {
    m.planned_q_rad = joints_rad(r.planned().joints(), what, "planned.joints");
  }
  if (r.has_motorstate()) m.motor_state = static_cast<MotorState>(r.motorstate().state());
  if (r.has_mcistate()) m.mci_state = static_cast<MciState>(r.mcistate().state());
  if (r.has_rapidexecstate()) {
    m.rapid_state = static_cast<RapidState>(r.rapidexecstate().state());
  }
  m.convergence_met = r.mciconvergencemet();
  if (r.has_measuredforce()) {
    const auto& f = r.measuredforce();
    m.force_active = f.fcactive();
    if (f.force_size() > 0) {
      if (f.force_size() != 6) {
        throw EgmError(fmt::format("EgmRobot: measuredForce has {} values (6: Fx Fy Fz Tx Ty Tz)",
                                   f.force_size()));
      }
      std::array<double, 6> v{};
      for (int i = 0; i < 6; ++i) v[i] = finite(f.force(i), what, "measuredForce");
      m.force = v;
    }
  }
  if (r.has_utilizationrate()) m.utilization_percent = r.utilizationrate();
  return m;
}

Bytes encode(const SensorMessage& m) {
  constexpr const char* what = "EgmSensor";
  abb::egm::EgmSensor s;
  auto* h = s.mutable_header();
  h->set_seqno(m.seqno);
  h->set_tm(m.tm_ms);
  h->set_mtype(abb::egm::EgmHeader::MSGTYPE_CORRECTION);
  put_joints_deg(s.mutable_planned()->mutable_joints(), m.q_rad, what);
  if (m.qd_rad_s) put_joints_deg(s.mutable_speedref()->mutable_joints(), *m.qd_rad_s, what);
  return serialize(s, what);
}

SensorMessage decode_sensor(ByteSpan datagram) {
  constexpr const char* what = "EgmSensor";
  abb::egm::EgmSensor s;
  parse(s, datagram, what);
  if (!s.has_header()) throw EgmError("EgmSensor: no header");
  check_header(s.header(), abb::egm::EgmHeader::MSGTYPE_CORRECTION, what);
  if (!s.has_planned() || !s.planned().has_joints()) {
    throw EgmError("EgmSensor: no planned joints (joint mode needs planned.joints)");
  }
  SensorMessage m;
  m.seqno = s.header().seqno();
  m.tm_ms = s.header().tm();
  m.q_rad = joints_rad(s.planned().joints(), what, "planned.joints");
  if (s.has_speedref() && s.speedref().has_joints()) {
    m.qd_rad_s = joints_rad(s.speedref().joints(), what, "speedRef.joints");
  }
  return m;
}

}  // namespace testbed::protocols::egm
