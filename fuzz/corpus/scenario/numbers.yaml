control: {rate_hz: .nan}
seed: 99999999999999999999
