end_reason: arrived
