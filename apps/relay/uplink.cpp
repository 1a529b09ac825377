// apps/relay/uplink.cpp — the uplink line formatter (see uplink.hpp).
// SPDX-License-Identifier: Apache-2.0
#include "apps/relay/uplink.hpp"

namespace relay {
namespace {

kernel::FlashString kindName(UplinkKind kind) {
  switch (kind) {
    case UplinkKind::None:
      return PN_FLASH_STRING("none");
    case UplinkKind::Boot:
      return PN_FLASH_STRING("boot");
    case UplinkKind::Data:
      return PN_FLASH_STRING("data");
    case UplinkKind::Duplicate:
      return PN_FLASH_STRING("dup");
    case UplinkKind::StaleBoot:
      return PN_FLASH_STRING("stale_boot");
    case UplinkKind::Done:
      return PN_FLASH_STRING("done");
    case UplinkKind::Beacon:
      return PN_FLASH_STRING("beacon");
    case UplinkKind::OutOfService:
      return PN_FLASH_STRING("out_of_service");
    case UplinkKind::InService:
      return PN_FLASH_STRING("in_service");
    case UplinkKind::Rejected:
      return PN_FLASH_STRING("reject");
    case UplinkKind::ConfigSaved:
      return PN_FLASH_STRING("config_saved");
  }
  return PN_FLASH_STRING("unknown");
}

kernel::FlashString activityName(session::RobotActivity activity) {
  switch (activity) {
    case session::RobotActivity::Moving:
      return PN_FLASH_STRING("moving");
    case session::RobotActivity::Stopped:
      return PN_FLASH_STRING("stopped");
    case session::RobotActivity::Turning:
      return PN_FLASH_STRING("turning");
    case session::RobotActivity::Turned:
      return PN_FLASH_STRING("turned");
    case session::RobotActivity::Failed:
      return PN_FLASH_STRING("failed");
  }
  return PN_FLASH_STRING("unknown");
}

kernel::FlashString decodeErrorName(session::DecodeError error) {
  switch (error) {
    case session::DecodeError::None:
      return PN_FLASH_STRING("none");
    case session::DecodeError::TooShort:
      return PN_FLASH_STRING("too_short");
    case session::DecodeError::BadVersion:
      return PN_FLASH_STRING("bad_version");
    case session::DecodeError::UnknownType:
      return PN_FLASH_STRING("unknown_type");
    case session::DecodeError::WrongLength:
      return PN_FLASH_STRING("wrong_length");
    case session::DecodeError::BadAddress:
      return PN_FLASH_STRING("bad_address");
    case session::DecodeError::FieldRange:
      return PN_FLASH_STRING("field_range");
  }
  return PN_FLASH_STRING("unknown");
}

kernel::FlashString serviceReasonName(ServiceReason reason) {
  switch (reason) {
    case ServiceReason::Turned:
      return PN_FLASH_STRING("turned");
    case ServiceReason::PassedOn:
      return PN_FLASH_STRING("passed_on");
    case ServiceReason::Console:
      return PN_FLASH_STRING("console");
    case ServiceReason::Config:
      return PN_FLASH_STRING("config");
  }
  return PN_FLASH_STRING("unknown");
}

void appendSignedField(common::TextBuffer& out, kernel::FlashString key, int32_t value) {
  out.append(' ').append(key).append('=').appendSigned(value);
}

void appendPacketIdentity(const UplinkEvent& event, common::TextBuffer& out) {
  out.appendField(PN_FLASH_STRING("boot"), event.bootId);
  out.appendField(PN_FLASH_STRING("seq"), event.sequence);
}

}  // namespace

void formatUplinkLine(const UplinkEvent& event, uint16_t rna, common::TextBuffer& out) {
  if (event.kind == UplinkKind::None) {
    return;
  }
  out.append(PN_FLASH_STRING("PNU")).appendUnsigned(kUplinkVersion);
  out.appendField(PN_FLASH_STRING("t_ms"), event.nowMs);
  out.appendField(PN_FLASH_STRING("rna"), rna);
  out.append(PN_FLASH_STRING(" ev=")).append(kindName(event.kind));
  switch (event.kind) {
    case UplinkKind::None:
      break;
    case UplinkKind::Boot:
    case UplinkKind::ConfigSaved:
      out.append(PN_FLASH_STRING(" config=")).append(configStatusName(event.configStatus));
      if (event.kind == UplinkKind::Boot) {
        out.appendField(PN_FLASH_STRING("state"), event.state);
      }
      break;
    case UplinkKind::Data:
      appendPacketIdentity(event, out);
      out.appendField(PN_FLASH_STRING("taken_ms"), event.record.takenMs);
      for (uint8_t i = 0; i < session::kSensorCount; ++i) {
        out.append(PN_FLASH_STRING(" s")).appendUnsigned(i).append(PN_FLASH_STRING("_milli="));
        out.appendSigned(event.record.values[i]);
      }
      out.appendField(PN_FLASH_STRING("flags"), event.record.flags);
      appendSignedField(out, PN_FLASH_STRING("rssi_dbm"), event.rssiDbm);
      break;
    case UplinkKind::Duplicate:
    case UplinkKind::StaleBoot:
      appendPacketIdentity(event, out);
      appendSignedField(out, PN_FLASH_STRING("rssi_dbm"), event.rssiDbm);
      break;
    case UplinkKind::Done:
      appendPacketIdentity(event, out);
      out.appendField(PN_FLASH_STRING("delivered"), event.delivered);
      out.appendField(PN_FLASH_STRING("held"), event.undelivered);
      out.appendField(PN_FLASH_STRING("counter"), event.counter);
      appendSignedField(out, PN_FLASH_STRING("rssi_dbm"), event.rssiDbm);
      break;
    case UplinkKind::Beacon:
      appendPacketIdentity(event, out);
      out.append(PN_FLASH_STRING(" activity=")).append(activityName(event.activity));
      out.appendField(PN_FLASH_STRING("last_rna"), event.lastRna);
      out.appendField(PN_FLASH_STRING("distance_cm"), event.distanceCm);
      appendSignedField(out, PN_FLASH_STRING("rssi_dbm"), event.rssiDbm);
      break;
    case UplinkKind::OutOfService:
    case UplinkKind::InService:
      out.append(PN_FLASH_STRING(" reason=")).append(serviceReasonName(event.serviceReason));
      break;
    case UplinkKind::Rejected:
      out.append(PN_FLASH_STRING(" reason=")).append(decodeErrorName(event.reason));
      appendSignedField(out, PN_FLASH_STRING("rssi_dbm"), event.rssiDbm);
      break;
  }
}

}  // namespace relay
