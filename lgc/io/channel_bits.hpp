#pragma once
// Named channel bits: the discretes the bench and the programs exchange. Channel numbers are octal
// and bits are numbered 1..15 as the AGC documentation numbers them.
//
// Source: the LM channel assignments as described in the Virtual AGC project's documentation
// (written down here from those tables, not copied from code). Channels 30-33 are inputs whose
// bits are active low on the real machine (0 = true); `active_low` records that, and
// Channels::test/set take the logical meaning. The bus adapter is the only other consumer of these
// names, so a bit that turns out to be misplaced is fixed here once.
#include <cstdint>

namespace lgc::io {

struct ChannelBit {
  std::uint8_t channel;  // octal channel number
  std::uint8_t bit;      // 1..15
  bool active_low = false;
  constexpr std::uint16_t mask() const { return static_cast<std::uint16_t>(1u << (bit - 1)); }
};

namespace chan {

// Whole channels.
inline constexpr std::uint8_t kDskyRelay = 010;   // OUT0: DSKY relay word (digit and sign latches)
inline constexpr std::uint8_t kDsalmout = 011;    // DSKY lamps and engine on/off
inline constexpr std::uint8_t kChan12 = 012;      // IMU and RR CDU control, LR position
inline constexpr std::uint8_t kChan13 = 013;      // radar select, TIME6 enable
inline constexpr std::uint8_t kChan14 = 014;      // CDU / gyro drive enables
inline constexpr std::uint8_t kKeyboard = 015;    // MAINDSKY key code (5 bits), raises KEYRUPT1
inline constexpr std::uint8_t kChan30 = 030;      // discretes in: aborts, IMU status
inline constexpr std::uint8_t kChan33 = 033;      // discretes in: RR and LR status

// Channel 11: engine and DSKY lamps.
inline constexpr ChannelBit kIssWarning{011, 1};
inline constexpr ChannelBit kComputerActivity{011, 2};
inline constexpr ChannelBit kUplinkActivity{011, 3};
inline constexpr ChannelBit kTempCaution{011, 4};
inline constexpr ChannelBit kKeyRelease{011, 5};
inline constexpr ChannelBit kVerbNounFlash{011, 6};
inline constexpr ChannelBit kOperatorError{011, 7};
inline constexpr ChannelBit kCautionReset{011, 10};
inline constexpr ChannelBit kEngineOn{011, 13};
inline constexpr ChannelBit kEngineOff{011, 14};

// Channel 12: IMU and RR CDU control, landing radar antenna.
inline constexpr ChannelBit kZeroRrCdus{012, 1};
inline constexpr ChannelBit kEnableRrErrorCounters{012, 2};
inline constexpr ChannelBit kImuCoarseAlign{012, 4};
inline constexpr ChannelBit kZeroImuCdus{012, 5};
inline constexpr ChannelBit kEnableImuErrorCounters{012, 6};
inline constexpr ChannelBit kDisplayInertialData{012, 8};
inline constexpr ChannelBit kLrPosition2Command{012, 13};
inline constexpr ChannelBit kRrAutotrackEnable{012, 14};
inline constexpr ChannelBit kIssTurnOnDelayComplete{012, 15};

// Channel 13: radar word selection (bits 1-3 pick RR range / RR range rate / LR altitude / LR
// velocity X,Y,Z), radar activity (start the read; RADARUPT follows), TIME6 enable.
inline constexpr std::uint16_t kRadarSelectMask = 07;
// The RR select codes: our choice, equal to rr_cmd_t.read_quantity's codes (the flown LM's
// select codes are not in our sources).
inline constexpr int kRadarSelectRrRange = 1;
inline constexpr int kRadarSelectRrRangeRate = 2;
// The LR select codes: our choice too, continuing the order of the channel's description above
// (LR altitude, then velocity X, Y, Z). The bus adapter maps them onto lr_cmd_t.read_quantity
// (1 altitude, 2 VX, 3 VY, 4 VZ).
inline constexpr int kRadarSelectLrAltitude = 3;
inline constexpr int kRadarSelectLrVx = 4;
inline constexpr int kRadarSelectLrVy = 5;
inline constexpr int kRadarSelectLrVz = 6;
inline constexpr ChannelBit kRadarActivity{013, 4};
inline constexpr ChannelBit kTestAlarms{013, 10};
inline constexpr ChannelBit kEnableStandby{013, 11};
inline constexpr ChannelBit kEnableT6Rupt{013, 15};

// Channel 14: drive the CDU command counters out to the CDUs (one bit per counter).
inline constexpr ChannelBit kDriveCduX{014, 15};
inline constexpr ChannelBit kDriveCduY{014, 14};
inline constexpr ChannelBit kDriveCduZ{014, 13};
inline constexpr ChannelBit kDriveOptY{014, 12};  // RR trunnion (CDUT)
inline constexpr ChannelBit kDriveOptX{014, 11};  // RR shaft (CDUS)
inline constexpr ChannelBit kGyroActivity{014, 10};
// Send the THRUST counter's pulses to the descent engine's DECA (Luminary THROTTLE sets it with
// each throttle increment; the DECA adds them to the throttle command).
inline constexpr ChannelBit kDriveThrust{014, 4};

// Channel 30 (active low): aborts and IMU status.
inline constexpr ChannelBit kAbortWithDescent{030, 1, true};
inline constexpr ChannelBit kAbortWithAscent{030, 4, true};
inline constexpr ChannelBit kImuOperate{030, 9, true};
inline constexpr ChannelBit kGuidanceControl{030, 10, true};
inline constexpr ChannelBit kImuCage{030, 11, true};
inline constexpr ChannelBit kImuFail{030, 13, true};
inline constexpr ChannelBit kIssTurnOnRequest{030, 14, true};
inline constexpr ChannelBit kStableMemberTempOk{030, 15, true};

// Channel 33 (active low): rendezvous and landing radar status.
inline constexpr ChannelBit kRrAutoPowerOn{033, 2, true};
inline constexpr ChannelBit kRrRangeLowScale{033, 3, true};
inline constexpr ChannelBit kRrDataGood{033, 4, true};
inline constexpr ChannelBit kLrRangeDataGood{033, 5, true};
inline constexpr ChannelBit kLrPosition1{033, 6, true};
inline constexpr ChannelBit kLrPosition2{033, 7, true};
inline constexpr ChannelBit kLrVelocityDataGood{033, 8, true};
inline constexpr ChannelBit kLrRangeLowScale{033, 9, true};

}  // namespace chan
}  // namespace lgc::io
