// Seed 2's strain-gauge force sensor on an Arduino Uno, as the testbed's `serial` backend
// (protocol: arduino) and `testbed virtual sensor --protocol arduino` speak it.
//
// Hardware (thesis section 3, "own developed force sensor"): a strain-gauge Wheatstone bridge,
// an instrumentation amplifier, its output on A0 of the Uno's 10-bit 0..5 V ADC (0..1023).
//
// Protocol (thesis appendix A.3 and section 4.3.4): 115200 baud 8N1; the host sends the byte
// 't'; the sketch answers one line, the filtered force in newtons with 5 decimals, as
// Serial.println(force, 5) prints it ("4.90500\r\n"). Any other byte is ignored.
//
// Where the numbers come from:
//   - the calibration, grams = (adc - 155.7811) / 0.51620, is the first-degree least-squares
//     fit of thesis figure 3.13 (weights on a kitchen scale), as used in the appendix A.3
//     listing; newtons = grams / 1000 * 9.81 (the thesis's g);
//   - the moving average's window is 150 samples in the listing (the text of section 3 says
//     50): kWindow below, 150 as in the code that ran;
//   - the thesis gives the ADC rate as 10000 samples/s; this loop samples as fast as
//     analogRead allows (about 9 kHz on a Uno), one sample per loop pass, as the listing does.
//
// Recalibrate for your own gauge: record (adc, grams) pairs with known weights and fit a line;
// put its offset and slope in kAdcOffset and kAdcPerGram.
//
// Written for this project from the thesis's description; the HX711 variant (a 24-bit bridge
// ADC instead of the amplifier and A0) is selected with USE_HX711 and needs the "HX711"
// library by Bogdan Necula from the Arduino Library Manager; its calibration is your own.

// #define USE_HX711 1

#ifdef USE_HX711
#include <HX711.h>
const int kHx711DataPin = 3;
const int kHx711ClockPin = 2;
const float kHx711CountsPerGram = 420.0;  // example only: calibrate with known weights
HX711 scale;
#endif

const long kBaud = 115200;
const int kAnalogPin = A0;
const double kAdcOffset = 155.7811;  // ADC counts at 0 g (thesis figure 3.13 fit)
const double kAdcPerGram = 0.51620;  // ADC counts per gram (same fit)
const double kGravity_m_s2 = 9.81;
const int kWindow = 150;  // moving average window, samples (appendix A.3)
const char kRequestByte = 't';
const int kDecimals = 5;

double window_N[kWindow];  // the last kWindow samples, a ring
double window_sum_N = 0.0;
int next_slot = 0;

double sample_newtons() {
#ifdef USE_HX711
  const double grams = scale.get_units(1);
#else
  const int adc = analogRead(kAnalogPin);  // 0..1023 for 0..5 V
  const double grams = (adc - kAdcOffset) / kAdcPerGram;
#endif
  return grams / 1000.0 * kGravity_m_s2;
}

void setup() {
  Serial.begin(kBaud);
#ifdef USE_HX711
  scale.begin(kHx711DataPin, kHx711ClockPin);
  scale.set_scale(kHx711CountsPerGram);
  scale.tare();
#endif
  // Fill the window with the first reading so the first answers are not pulled toward 0.
  const double first_N = sample_newtons();
  for (int k = 0; k < kWindow; ++k) window_N[k] = first_N;
  window_sum_N = first_N * kWindow;
}

void loop() {
  // Moving average: replace the oldest sample of the ring and keep the sum running.
  const double sample_N = sample_newtons();
  window_sum_N += sample_N - window_N[next_slot];
  window_N[next_slot] = sample_N;
  next_slot = (next_slot + 1) % kWindow;

  // Answer every queued request with the current average (no blocking read: sampling goes on).
  while (Serial.available() > 0) {
    if (Serial.read() == kRequestByte) Serial.println(window_sum_N / kWindow, kDecimals);
  }
}
