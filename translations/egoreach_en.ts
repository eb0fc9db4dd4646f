<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>ProgressReport</name>
    <message>
        <source>%1 dB</source>
        <translation>%1 dB</translation>
    </message>
    <message>
        <source>below %1</source>
        <translation>below %1</translation>
    </message>
    <message>
        <source>above %1</source>
        <translation>above %1</translation>
    </message>
    <message>
        <source>%1 ± %2 dB</source>
        <translation>%1 ± %2 dB</translation>
    </message>
    <message>
        <source>Progress report of %1</source>
        <translation>Progress report of %1</translation>
    </message>
    <message>
        <source>EgoReach %1 – progress report</source>
        <translation>EgoReach %1 – progress report</translation>
    </message>
    <message>
        <source>Generated %1</source>
        <translation>Generated %1</translation>
    </message>
    <message>
        <source>Page %1 of %2</source>
        <translation>Page %1 of %2</translation>
    </message>
    <message>
        <source>Identified: contains the patient&apos;s name</source>
        <translation>Identified: contains the patient&apos;s name</translation>
    </message>
    <message>
        <source>Pseudonymised</source>
        <translation>Pseudonymised</translation>
    </message>
    <message>
        <source>Patient %1</source>
        <translation>Patient %1</translation>
    </message>
    <message>
        <source>Period %1 to %2</source>
        <translation>Period %1 to %2</translation>
    </message>
    <message>
        <source>Progress report</source>
        <translation>Progress report</translation>
    </message>
    <message>
        <source>Patient: %1</source>
        <translation>Patient: %1</translation>
    </message>
    <message>
        <source>Name: %1</source>
        <translation>Name: %1</translation>
    </message>
    <message>
        <source>Birth year: %1</source>
        <translation>Birth year: %1</translation>
    </message>
    <message>
        <source>Affected side: %1</source>
        <translation>Affected side: %1</translation>
    </message>
    <message>
        <source>Reporting period: %1 to %2</source>
        <translation>Reporting period: %1 to %2</translation>
    </message>
    <message>
        <source>Sessions in the period: %1</source>
        <translation>Sessions in the period: %1</translation>
    </message>
    <message>
        <source>Prescription and gain policy</source>
        <translation>Prescription and gain policy</translation>
    </message>
    <message>
        <source>No program was prescribed during the period.</source>
        <translation>No program was prescribed during the period.</translation>
    </message>
    <message>
        <source>%1 (from %2%3)</source>
        <translation>%1 (from %2%3)</translation>
    </message>
    <message>
        <source>, active</source>
        <translation>, active</translation>
    </message>
    <message>
        <source>, ended</source>
        <translation>, ended</translation>
    </message>
    <message>
        <source>Games: %1; %2 sessions per week, %3 trials per session.</source>
        <translation>Games: %1; %2 sessions per week, %3 trials per session.</translation>
    </message>
    <message>
        <source>Gain policy: %1, starting at %2; limits %3 to %4 (the games never leave them).</source>
        <translation>Gain policy: %1, starting at %2; limits %3 to %4 (the games never leave them).</translation>
    </message>
    <message>
        <source>Distortion: %1.</source>
        <translation>Distortion: %1.</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sessions</translation>
    </message>
    <message>
        <source>No session in the period.</source>
        <translation>No session in the period.</translation>
    </message>
    <message>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <source>#</source>
        <translation>#</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Game</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Trials</translation>
    </message>
    <message>
        <source>Success</source>
        <translation>Success</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Gain</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Movement time (s)</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Detection threshold (JND) of each sign</source>
        <translation>Detection threshold (JND) of each sign</translation>
    </message>
    <message>
        <source>No calibration in the period.</source>
        <translation>No calibration in the period.</translation>
    </message>
    <message>
        <source>Amplification and hindrance: the maximum-likelihood fit on every answer of that sign, ± its standard error; a bound when the answers do not locate the JND. Stored: the estimate the gain policy uses.</source>
        <translation>Amplification and hindrance: the maximum-likelihood fit on every answer of that sign, ± its standard error; a bound when the answers do not locate the JND. Stored: the estimate the gain policy uses.</translation>
    </message>
    <message>
        <source>Method</source>
        <translation>Method</translation>
    </message>
    <message>
        <source>Stored</source>
        <translation>Stored</translation>
    </message>
    <message>
        <source>Amplification</source>
        <translation>Amplification</translation>
    </message>
    <message>
        <source>Hindrance</source>
        <translation>Hindrance</translation>
    </message>
    <message>
        <source>Answers</source>
        <translation>Answers</translation>
    </message>
    <message>
        <source>Charts</source>
        <translation>Charts</translation>
    </message>
    <message>
        <source>Gain and JND over the sessions</source>
        <translation>Gain and JND over the sessions</translation>
    </message>
    <message>
        <source>dB</source>
        <translation>dB</translation>
    </message>
    <message>
        <source>session gain</source>
        <translation>session gain</translation>
    </message>
    <message>
        <source>JND (stored)</source>
        <translation>JND (stored)</translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation>Success rate</translation>
    </message>
    <message>
        <source>success (%)</source>
        <translation>success (%)</translation>
    </message>
    <message>
        <source>success rate</source>
        <translation>success rate</translation>
    </message>
    <message>
        <source>Smoothness (SPARC, closer to 0 is smoother)</source>
        <translation>Smoothness (SPARC, closer to 0 is smoother)</translation>
    </message>
    <message>
        <source>mean SPARC</source>
        <translation>mean SPARC</translation>
    </message>
    <message>
        <source>Movement time</source>
        <translation>Movement time</translation>
    </message>
    <message>
        <source>time (s)</source>
        <translation>time (s)</translation>
    </message>
    <message>
        <source>mean movement time</source>
        <translation>mean movement time</translation>
    </message>
    <message>
        <source>Questionnaires and clinical scores</source>
        <translation>Questionnaires and clinical scores</translation>
    </message>
    <message>
        <source>No questionnaire or clinical score in the period.</source>
        <translation>No questionnaire or clinical score in the period.</translation>
    </message>
    <message>
        <source>%1 (%2)</source>
        <translation>%1 (%2)</translation>
    </message>
    <message>
        <source>%1 (%2, version %3)</source>
        <translation>%1 (%2, version %3)</translation>
    </message>
    <message>
        <source>%1 side</source>
        <translation>%1 side</translation>
    </message>
    <message>
        <source>range %1</source>
        <translation>range %1</translation>
    </message>
    <message>
        <source>Unconfirmed: %1</source>
        <translation>Unconfirmed: %1</translation>
    </message>
    <message>
        <source>%1 further scales are in the CSV and FHIR exports.</source>
        <translation>%1 further scales are in the CSV and FHIR exports.</translation>
    </message>
    <message>
        <source>Assessment and plan</source>
        <translation>Assessment and plan</translation>
    </message>
    <message>
        <source>Assessment</source>
        <translation>Assessment</translation>
    </message>
    <message>
        <source>Plan</source>
        <translation>Plan</translation>
    </message>
    <message>
        <source>Role: %1</source>
        <translation>Role: %1</translation>
    </message>
    <message>
        <source>Date:</source>
        <translation>Date:</translation>
    </message>
    <message>
        <source>Signature:</source>
        <translation>Signature:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui</name>
    <message>
        <source>%1 dB (×%2)</source>
        <translation>%1 dB (×%2)</translation>
    </message>
    <message>
        <source>left</source>
        <translation>left</translation>
    </message>
    <message>
        <source>right</source>
        <translation>right</translation>
    </message>
    <message>
        <source>both</source>
        <translation>both</translation>
    </message>
    <message>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <source>left-handed</source>
        <translation>left-handed</translation>
    </message>
    <message>
        <source>right-handed</source>
        <translation>right-handed</translation>
    </message>
    <message>
        <source>ambidextrous</source>
        <translation>ambidextrous</translation>
    </message>
    <message>
        <source>unknown</source>
        <translation>unknown</translation>
    </message>
    <message>
        <source>female</source>
        <translation>female</translation>
    </message>
    <message>
        <source>male</source>
        <translation>male</translation>
    </message>
    <message>
        <source>other</source>
        <translation>other</translation>
    </message>
    <message>
        <source>80 % of the JND (unnoticed help)</source>
        <translation>80 % of the JND (unnoticed help)</translation>
    </message>
    <message>
        <source>performance-based</source>
        <translation>performance-based</translation>
    </message>
    <message>
        <source>fixed gain</source>
        <translation>fixed gain</translation>
    </message>
    <message>
        <source>administrator</source>
        <translation>administrator</translation>
    </message>
    <message>
        <source>therapist</source>
        <translation>therapist</translation>
    </message>
    <message>
        <source>patient kiosk</source>
        <translation>patient kiosk</translation>
    </message>
    <message>
        <source>running</source>
        <translation>running</translation>
    </message>
    <message>
        <source>completed</source>
        <translation>completed</translation>
    </message>
    <message>
        <source>stopped</source>
        <translation>stopped</translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation>interrupted</translation>
    </message>
    <message>
        <source>Give the program a name.</source>
        <translation>Give the program a name.</translation>
    </message>
    <message>
        <source>Choose at least one game.</source>
        <translation>Choose at least one game.</translation>
    </message>
    <message>
        <source>Between 1 and 21 sessions a week.</source>
        <translation>Between 1 and 21 sessions a week.</translation>
    </message>
    <message>
        <source>Between 1 and 1000 trials a session.</source>
        <translation>Between 1 and 1000 trials a session.</translation>
    </message>
    <message>
        <source>Choose a gain policy.</source>
        <translation>Choose a gain policy.</translation>
    </message>
    <message>
        <source>Between -20 and +20 dB.</source>
        <translation>Between -20 and +20 dB.</translation>
    </message>
    <message>
        <source>The lowest gain is a hindrance limit: 0 dB or below.</source>
        <translation>The lowest gain is a hindrance limit: 0 dB or below.</translation>
    </message>
    <message>
        <source>The highest gain is an amplification limit: 0 dB or above.</source>
        <translation>The highest gain is an amplification limit: 0 dB or above.</translation>
    </message>
    <message>
        <source>The gain must lie within the safety limits (%1 to %2).</source>
        <translation>The gain must lie within the safety limits (%1 to %2).</translation>
    </message>
    <message>
        <source>This policy needs the patient&apos;s JND: calibrate the patient first.</source>
        <translation>This policy needs the patient&apos;s JND: calibrate the patient first.</translation>
    </message>
    <message>
        <source>The gain %1 is above the patient&apos;s JND (%2): the patient will probably notice the distortion.</source>
        <translation>The gain %1 is above the patient&apos;s JND (%2): the patient will probably notice the distortion.</translation>
    </message>
    <message>
        <source>The highest gain allowed (%1) is above the patient&apos;s JND (%2).</source>
        <translation>The highest gain allowed (%1) is above the patient&apos;s JND (%2).</translation>
    </message>
    <message>
        <source>The safety limits cut the policy&apos;s gain: it proposes %1, the limits allow at most %2.</source>
        <translation>The safety limits cut the policy&apos;s gain: it proposes %1, the limits allow at most %2.</translation>
    </message>
    <message>
        <source>The safety limits leave a single gain: a performance-based policy cannot adapt it.</source>
        <translation>The safety limits leave a single gain: a performance-based policy cannot adapt it.</translation>
    </message>
    <message>
        <source>Restoring the database…</source>
        <translation>Restoring the database…</translation>
    </message>
    <message>
        <source>failed</source>
        <translation>failed</translation>
    </message>
    <message>
        <source>planned</source>
        <translation>planned</translation>
    </message>
    <message>
        <source>cancelled</source>
        <translation>cancelled</translation>
    </message>
    <message>
        <source>exponential, near the body</source>
        <translation>exponential, near the body</translation>
    </message>
    <message>
        <source>cosine, near the body</source>
        <translation>cosine, near the body</translation>
    </message>
    <message>
        <source>uniform gain</source>
        <translation>uniform gain</translation>
    </message>
    <message>
        <source>Choose a distortion function.</source>
        <translation>Choose a distortion function.</translation>
    </message>
    <message>
        <source>Between -%1 and +%1 m.</source>
        <translation>Between -%1 and +%1 m.</translation>
    </message>
    <message>
        <source>Between -%1 and +%1.</source>
        <translation>Between -%1 and +%1.</translation>
    </message>
    <message>
        <source>Between %1 and %2 m.</source>
        <translation>Between %1 and %2 m.</translation>
    </message>
    <message>
        <source>The gain policies adapt a uniform gain: an exponential or cosine distortion takes the fixed policy.</source>
        <translation>The gain policies adapt a uniform gain: an exponential or cosine distortion takes the fixed policy.</translation>
    </message>
    <message>
        <source>An exponential or cosine distortion has no uniform gain: set it to 0 dB.</source>
        <translation>An exponential or cosine distortion has no uniform gain: set it to 0 dB.</translation>
    </message>
    <message>
        <source>A strength of 0 leaves the movement as it is.</source>
        <translation>A strength of 0 leaves the movement as it is.</translation>
    </message>
    <message>
        <source>The cosine strength %1 m is beyond the action range / pi (%2 m): the displayed hand will move backwards while the real hand moves forwards.</source>
        <translation>The cosine strength %1 m is beyond the action range / pi (%2 m): the displayed hand will move backwards while the real hand moves forwards.</translation>
    </message>
    <message>
        <source>The distortion amplifies the movement but the safety limits allow no amplification (highest gain %1).</source>
        <translation>The distortion amplifies the movement but the safety limits allow no amplification (highest gain %1).</translation>
    </message>
    <message>
        <source>The distortion hinders the movement but the safety limits allow no hindrance (lowest gain %1).</source>
        <translation>The distortion hinders the movement but the safety limits allow no hindrance (lowest gain %1).</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AdminPage</name>
    <message>
        <source>Administration</source>
        <translation>Administration</translation>
    </message>
    <message>
        <source>&amp;Accounts</source>
        <translation>&amp;Accounts</translation>
    </message>
    <message>
        <source>Audit &amp;log</source>
        <translation>Audit &amp;log</translation>
    </message>
    <message>
        <source>&amp;Database</source>
        <translation>&amp;Database</translation>
    </message>
    <message>
        <source>Accounts</source>
        <translation>Accounts</translation>
    </message>
    <message>
        <source>&amp;Unlock the selected account</source>
        <translation>&amp;Unlock the selected account</translation>
    </message>
    <message>
        <source>New account</source>
        <translation>New account</translation>
    </message>
    <message>
        <source>User &amp;name:</source>
        <translation>User &amp;name:</translation>
    </message>
    <message>
        <source>&amp;Full name:</source>
        <translation>&amp;Full name:</translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation>&amp;Role:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>Kiosk&apos;s &amp;patient:</source>
        <translation>Kiosk&apos;s &amp;patient:</translation>
    </message>
    <message>
        <source>&amp;Create the account</source>
        <translation>&amp;Create the account</translation>
    </message>
    <message>
        <source>%1 is unlocked.</source>
        <translation>%1 is unlocked.</translation>
    </message>
    <message>
        <source>Filter by user</source>
        <translation>Filter by user</translation>
    </message>
    <message>
        <source>Filter by patient number</source>
        <translation>Filter by patient number</translation>
    </message>
    <message>
        <source>Only between these &amp;dates</source>
        <translation>Only between these &amp;dates</translation>
    </message>
    <message>
        <source>From</source>
        <translation>From</translation>
    </message>
    <message>
        <source>To (inclusive)</source>
        <translation>To (inclusive)</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;User:</translation>
    </message>
    <message>
        <source>&amp;Patient number:</source>
        <translation>&amp;Patient number:</translation>
    </message>
    <message>
        <source>From / to:</source>
        <translation>From / to:</translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation>Audit log</translation>
    </message>
    <message>
        <source>&amp;Back up…</source>
        <translation>&amp;Back up…</translation>
    </message>
    <message>
        <source>&amp;Restore…</source>
        <translation>&amp;Restore…</translation>
    </message>
    <message>
        <source>&amp;Check the database</source>
        <translation>&amp;Check the database</translation>
    </message>
    <message>
        <source>Back up the database to</source>
        <translation>Back up the database to</translation>
    </message>
    <message>
        <source>SQLite (*.sqlite)</source>
        <translation>SQLite (*.sqlite)</translation>
    </message>
    <message>
        <source>Backed up to %1.</source>
        <translation>Backed up to %1.</translation>
    </message>
    <message>
        <source>Restore the database from</source>
        <translation>Restore the database from</translation>
    </message>
    <message>
        <source>Restore</source>
        <translation>Restore</translation>
    </message>
    <message>
        <source>The database&apos;s content will be replaced by the backup %1. Everyone must sign in again. Continue?</source>
        <translation>The database&apos;s content will be replaced by the backup %1. Everyone must sign in again. Continue?</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>User name</translation>
    </message>
    <message>
        <source>Full name</source>
        <translation>Full name</translation>
    </message>
    <message>
        <source>Role</source>
        <translation>Role</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>State</source>
        <translation>State</translation>
    </message>
    <message>
        <source>inactive</source>
        <translation>inactive</translation>
    </message>
    <message>
        <source>locked</source>
        <translation>locked</translation>
    </message>
    <message>
        <source>active</source>
        <translation>active</translation>
    </message>
    <message>
        <source>(none: staff account)</source>
        <translation>(none: staff account)</translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation>Database: %1</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Enter a user name.</translation>
    </message>
    <message>
        <source>Enter the person&apos;s name.</source>
        <translation>Enter the person&apos;s name.</translation>
    </message>
    <message>
        <source>Choose a role.</source>
        <translation>Choose a role.</translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation>The password needs at least %1 characters.</translation>
    </message>
    <message>
        <source>A kiosk account belongs to one patient.</source>
        <translation>A kiosk account belongs to one patient.</translation>
    </message>
    <message>
        <source>Only a kiosk account belongs to a patient.</source>
        <translation>Only a kiosk account belongs to a patient.</translation>
    </message>
    <message>
        <source>This user name is already taken.</source>
        <translation>This user name is already taken.</translation>
    </message>
    <message>
        <source>Account %1 created.</source>
        <translation>Account %1 created.</translation>
    </message>
    <message>
        <source>Backing up the database…</source>
        <translation>Backing up the database…</translation>
    </message>
    <message>
        <source>Checking the database…</source>
        <translation>Checking the database…</translation>
    </message>
    <message>
        <source>The database is intact (schema version %1).</source>
        <translation>The database is intact (schema version %1).</translation>
    </message>
    <message>
        <source>The database has problems:</source>
        <translation>The database has problems:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AuditLogModel</name>
    <message>
        <source>When</source>
        <translation>When</translation>
    </message>
    <message>
        <source>Who</source>
        <translation>Who</translation>
    </message>
    <message>
        <source>Action</source>
        <translation>Action</translation>
    </message>
    <message>
        <source>Table</source>
        <translation>Table</translation>
    </message>
    <message>
        <source>Row</source>
        <translation>Row</translation>
    </message>
    <message>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <source>Details</source>
        <translation>Details</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::CalibrationPage</name>
    <message>
        <source>%1: no answers</source>
        <translation>%1: no answers</translation>
    </message>
    <message>
        <source>%1: below %2 (%3 answers; every level presented was noticed)</source>
        <translation>%1: below %2 (%3 answers; every level presented was noticed)</translation>
    </message>
    <message>
        <source>%1: above %2 (%3 answers; no level presented was noticed)</source>
        <translation>%1: above %2 (%3 answers; no level presented was noticed)</translation>
    </message>
    <message>
        <source>%1: %2 ± %3 dB (%4 answers)</source>
        <translation>%1: %2 ± %3 dB (%4 answers)</translation>
    </message>
    <message>
        <source>Output of the calibration game</source>
        <translation>Output of the calibration game</translation>
    </message>
    <message>
        <source>Answers and fitted psychometric curves</source>
        <translation>Answers and fitted psychometric curves</translation>
    </message>
    <message>
        <source>Calibration of %1</source>
        <translation>Calibration of %1</translation>
    </message>
    <message>
        <source>No calibration yet.</source>
        <translation>No calibration yet.</translation>
    </message>
    <message>
        <source>Calibrated %1. JND fitted on every answer:
%2
%3</source>
        <translation>Calibrated %1. JND fitted on every answer:
%2
%3</translation>
    </message>
    <message>
        <source>Amplification</source>
        <translation>Amplification</translation>
    </message>
    <message>
        <source>Hindrance</source>
        <translation>Hindrance</translation>
    </message>
    <message>
        <source>Share of answers “I noticed a distortion”</source>
        <translation>Share of answers “I noticed a distortion”</translation>
    </message>
    <message>
        <source>Distortion |gain| (dB)</source>
        <translation>Distortion |gain| (dB)</translation>
    </message>
    <message>
        <source>P(noticed)</source>
        <translation>P(noticed)</translation>
    </message>
    <message>
        <source>%1 answers</source>
        <translation>%1 answers</translation>
    </message>
    <message>
        <source>%1 fit</source>
        <translation>%1 fit</translation>
    </message>
    <message>
        <source>Where the calibration is played</source>
        <translation>Where the calibration is played</translation>
    </message>
    <message>
        <source>&amp;Start the calibration</source>
        <translation>&amp;Start the calibration</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::DatabaseLocationForm</name>
    <message>
        <source>Database location (used at the next start)</source>
        <translation>Database location (used at the next start)</translation>
    </message>
    <message>
        <source>SQLite file on this computer</source>
        <translation>SQLite file on this computer</translation>
    </message>
    <message>
        <source>PostgreSQL server (several workstations)</source>
        <translation>PostgreSQL server (several workstations)</translation>
    </message>
    <message>
        <source>Keep the password in this user&apos;s password file (%1), readable by this user only</source>
        <translation>Keep the password in this user&apos;s password file (%1), readable by this user only</translation>
    </message>
    <message>
        <source>&amp;Kind:</source>
        <translation>&amp;Kind:</translation>
    </message>
    <message>
        <source>SQLite &amp;file:</source>
        <translation>SQLite &amp;file:</translation>
    </message>
    <message>
        <source>&amp;Server:</source>
        <translation>&amp;Server:</translation>
    </message>
    <message>
        <source>P&amp;ort:</source>
        <translation>P&amp;ort:</translation>
    </message>
    <message>
        <source>Database &amp;name:</source>
        <translation>Database &amp;name:</translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation>&amp;User:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>&amp;Test connection</source>
        <translation>&amp;Test connection</translation>
    </message>
    <message>
        <source>S&amp;witch to this database</source>
        <translation>S&amp;witch to this database</translation>
    </message>
    <message>
        <source>The stored PostgreSQL connection held a password: it was removed from the settings. Give the password below and keep it in the password file, or set PGPASSWORD, then test the connection.</source>
        <translation>The stored PostgreSQL connection held a password: it was removed from the settings. Give the password below and keep it in the password file, or set PGPASSWORD, then test the connection.</translation>
    </message>
    <message>
        <source>The stored PostgreSQL connection could not be read and was removed: enter the server again.</source>
        <translation>The stored PostgreSQL connection could not be read and was removed: enter the server again.</translation>
    </message>
    <message>
        <source>Enter the server&apos;s name or address.</source>
        <translation>Enter the server&apos;s name or address.</translation>
    </message>
    <message>
        <source>A server name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>A server name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</translation>
    </message>
    <message>
        <source>A port is a number from 1 to 65535 (usually 5432).</source>
        <translation>A port is a number from 1 to 65535 (usually 5432).</translation>
    </message>
    <message>
        <source>Enter the database&apos;s name.</source>
        <translation>Enter the database&apos;s name.</translation>
    </message>
    <message>
        <source>A database name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>A database name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</translation>
    </message>
    <message>
        <source>Enter the user the workstation connects as.</source>
        <translation>Enter the user the workstation connects as.</translation>
    </message>
    <message>
        <source>A user name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</source>
        <translation>A user name has no spaces, quotes, &apos;;&apos;, &apos;=&apos; or &apos;/&apos;.</translation>
    </message>
    <message>
        <source>A password has no line break.</source>
        <translation>A password has no line break.</translation>
    </message>
    <message>
        <source>Enter the password to keep.</source>
        <translation>Enter the password to keep.</translation>
    </message>
    <message>
        <source>Correct the fields marked above.</source>
        <translation>Correct the fields marked above.</translation>
    </message>
    <message>
        <source>Connecting to %1…</source>
        <translation>Connecting to %1…</translation>
    </message>
    <message>
        <source>The connection failed: %1</source>
        <translation>The connection failed: %1</translation>
    </message>
    <message>
        <source>Connected. The database is empty: the next start sets up a new clinic in it (its first administrator, or the demonstration clinic).</source>
        <translation>Connected. The database is empty: the next start sets up a new clinic in it (its first administrator, or the demonstration clinic).</translation>
    </message>
    <message>
        <source>Connected. The database is at schema version %1: the next start migrates it to version %2, keeping every row. Back it up first.</source>
        <translation>Connected. The database is at schema version %1: the next start migrates it to version %2, keeping every row. Back it up first.</translation>
    </message>
    <message>
        <source>Connected. The database is at schema version %1, this build&apos;s.</source>
        <translation>Connected. The database is at schema version %1, this build&apos;s.</translation>
    </message>
    <message>
        <source>Test the connection first.</source>
        <translation>Test the connection first.</translation>
    </message>
    <message>
        <source>The password could not be kept: %1</source>
        <translation>The password could not be kept: %1</translation>
    </message>
    <message>
        <source>Saved: the dashboard opens %1 at its next start.</source>
        <translation>Saved: the dashboard opens %1 at its next start.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ExportDialog</name>
    <message>
        <source>Export %1</source>
        <translation>Export %1</translation>
    </message>
    <message>
        <source>Progress report (PDF)</source>
        <translation>Progress report (PDF)</translation>
    </message>
    <message>
        <source>Tables (CSV, a new folder)</source>
        <translation>Tables (CSV, a new folder)</translation>
    </message>
    <message>
        <source>FHIR R4 bundle (JSON)</source>
        <translation>FHIR R4 bundle (JSON)</translation>
    </message>
    <message>
        <source>&amp;Format:</source>
        <translation>&amp;Format:</translation>
    </message>
    <message>
        <source>&amp;To:</source>
        <translation>&amp;To:</translation>
    </message>
    <message>
        <source>Identity:</source>
        <translation>Identity:</translation>
    </message>
    <message>
        <source>Empty: a box to write in on the printed report</source>
        <translation>Empty: a box to write in on the printed report</translation>
    </message>
    <message>
        <source>&amp;Assessment:</source>
        <translation>&amp;Assessment:</translation>
    </message>
    <message>
        <source>&amp;Plan:</source>
        <translation>&amp;Plan:</translation>
    </message>
    <message>
        <source>&amp;Browse…</source>
        <translation>&amp;Browse…</translation>
    </message>
    <message>
        <source>&amp;Save to:</source>
        <translation>&amp;Save to:</translation>
    </message>
    <message>
        <source>Save to</source>
        <translation>Save to</translation>
    </message>
    <message>
        <source>&amp;Export</source>
        <translation>&amp;Export</translation>
    </message>
    <message>
        <source>Export to</source>
        <translation>Export to</translation>
    </message>
    <message>
        <source>Only staff can export patient data.</source>
        <translation>Only staff can export patient data.</translation>
    </message>
    <message>
        <source>The period starts after it ends.</source>
        <translation>The period starts after it ends.</translation>
    </message>
    <message>
        <source>Choose where to save the export.</source>
        <translation>Choose where to save the export.</translation>
    </message>
    <message>
        <source>Exporting %1…</source>
        <translation>Exporting %1…</translation>
    </message>
    <message>
        <source>The export failed, nothing was written to %1: %2</source>
        <translation>The export failed, nothing was written to %1: %2</translation>
    </message>
    <message>
        <source>Exported the progress report of %1 to %2 (%3 pages).</source>
        <translation>Exported the progress report of %1 to %2 (%3 pages).</translation>
    </message>
    <message>
        <source>Exported %1 to %2.</source>
        <translation>Exported %1 to %2.</translation>
    </message>
    <message>
        <source>Fro&amp;m:</source>
        <translation>Fro&amp;m:</translation>
    </message>
    <message>
        <source>Include the patient&apos;s &amp;name (identified export)</source>
        <translation>Include the patient&apos;s &amp;name (identified export)</translation>
    </message>
    <message>
        <source>S&amp;igned by:</source>
        <translation>S&amp;igned by:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::FirstRunDialog</name>
    <message>
        <source>Welcome to EgoReach</source>
        <translation>Welcome to EgoReach</translation>
    </message>
    <message>
        <source>There is no clinical database yet. It will be created at:</source>
        <translation>There is no clinical database yet. It will be created at:</translation>
    </message>
    <message>
        <source>A new clinic with its first administrator</source>
        <translation>A new clinic with its first administrator</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>&amp;User name:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>&amp;Repeat the password:</source>
        <translation>&amp;Repeat the password:</translation>
    </message>
    <message>
        <source>&amp;Create the clinic</source>
        <translation>&amp;Create the clinic</translation>
    </message>
    <message>
        <source>Or try the product first</source>
        <translation>Or try the product first</translation>
    </message>
    <message>
        <source>The demonstration clinic has patients with simulated sessions.</source>
        <translation>The demonstration clinic has patients with simulated sessions.</translation>
    </message>
    <message>
        <source>Open the &amp;demonstration clinic</source>
        <translation>Open the &amp;demonstration clinic</translation>
    </message>
    <message>
        <source>Demonstration clinic</source>
        <translation>Demonstration clinic</translation>
    </message>
    <message>
        <source>Sign in with one of these accounts:
%1</source>
        <translation>Sign in with one of these accounts:
%1</translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation>Enter a user name.</translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation>The password needs at least %1 characters.</translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation>The two passwords differ.</translation>
    </message>
    <message>
        <source>Building the demonstration clinic…</source>
        <translation>Building the demonstration clinic…</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::GameProcess</name>
    <message>
        <source>The game could not be started (%1).</source>
        <translation>The game could not be started (%1).</translation>
    </message>
    <message>
        <source>The game stopped unexpectedly (crashed or was killed).</source>
        <translation>The game stopped unexpectedly (crashed or was killed).</translation>
    </message>
    <message>
        <source>The game ended with an error (exit status %1): %2</source>
        <translation>The game ended with an error (exit status %1): %2</translation>
    </message>
    <message>
        <source>no message</source>
        <translation>no message</translation>
    </message>
    <message>
        <source>The session was stopped early; its committed trials are kept.</source>
        <translation>The session was stopped early; its committed trials are kept.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::InstrumentForm</name>
    <message>
        <source>Official wording of the instrument.</source>
        <translation>Official wording of the instrument.</translation>
    </message>
    <message>
        <source>Item texts in our own words, not the authors&apos; wording.</source>
        <translation>Item texts in our own words, not the authors&apos; wording.</translation>
    </message>
    <message>
        <source>Unconfirmed in the published sources, the scores depend on it:</source>
        <translation>Unconfirmed in the published sources, the scores depend on it:</translation>
    </message>
    <message>
        <source>Scores</source>
        <translation>Scores</translation>
    </message>
    <message>
        <source>unconfirmed, see the note above</source>
        <translation>unconfirmed, see the note above</translation>
    </message>
    <message>
        <source>No answer: every item needs one.</source>
        <translation>No answer: every item needs one.</translation>
    </message>
    <message>
        <source>Some items have no answer.</source>
        <translation>Some items have no answer.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ItemInput</name>
    <message>
        <source>not entered</source>
        <translation>not entered</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::KioskPage</name>
    <message>
        <source>Hello! Today&apos;s exercises</source>
        <translation>Hello! Today&apos;s exercises</translation>
    </message>
    <message>
        <source>Nothing is prescribed for today. Please ask your therapist.</source>
        <translation>Nothing is prescribed for today. Please ask your therapist.</translation>
    </message>
    <message>
        <source>Start: %1</source>
        <translation>Start: %1</translation>
    </message>
    <message>
        <source>Well done, the session is over.</source>
        <translation>Well done, the session is over.</translation>
    </message>
    <message>
        <source>The session is running…</source>
        <translation>The session is running…</translation>
    </message>
    <message>
        <source>The questionnaire is not available.</source>
        <translation>The questionnaire is not available.</translation>
    </message>
    <message>
        <source>Thank you, your answers are saved.</source>
        <translation>Thank you, your answers are saved.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::KioskQuestionnaire</name>
    <message>
        <source>Thank you! Send your answers?</source>
        <translation>Thank you! Send your answers?</translation>
    </message>
    <message>
        <source>You can go back to change an answer.</source>
        <translation>You can go back to change an answer.</translation>
    </message>
    <message>
        <source>Back</source>
        <translation>Back</translation>
    </message>
    <message>
        <source>Next</source>
        <translation>Next</translation>
    </message>
    <message>
        <source>Send my answers</source>
        <translation>Send my answers</translation>
    </message>
    <message>
        <source>Question %1 of %2</source>
        <translation>Question %1 of %2</translation>
    </message>
    <message>
        <source>Please choose an answer.</source>
        <translation>Please choose an answer.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LockPage</name>
    <message>
        <source>The screen is locked</source>
        <translation>The screen is locked</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Password</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation>&amp;Unlock</translation>
    </message>
    <message>
        <source>S&amp;witch user</source>
        <translation>S&amp;witch user</translation>
    </message>
    <message>
        <source>Signed in: %1</source>
        <translation>Signed in: %1</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LoginDialog</name>
    <message>
        <source>This account is locked after too many wrong passwords. Try again later or ask an administrator to unlock it.</source>
        <translation>This account is locked after too many wrong passwords. Try again later or ask an administrator to unlock it.</translation>
    </message>
    <message>
        <source>Wrong user name or password.</source>
        <translation>Wrong user name or password.</translation>
    </message>
    <message>
        <source>EgoReach — sign in</source>
        <translation>EgoReach — sign in</translation>
    </message>
    <message>
        <source>Sign in with your EgoReach account.</source>
        <translation>Sign in with your EgoReach account.</translation>
    </message>
    <message>
        <source>User name</source>
        <translation>User name</translation>
    </message>
    <message>
        <source>Password</source>
        <translation>Password</translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation>&amp;User name:</translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation>&amp;Password:</translation>
    </message>
    <message>
        <source>&amp;Sign in</source>
        <translation>&amp;Sign in</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::MainWindow</name>
    <message>
        <source>EgoReach dashboard</source>
        <translation>EgoReach dashboard</translation>
    </message>
    <message>
        <source>Signed in as %1 (%2)</source>
        <translation>Signed in as %1 (%2)</translation>
    </message>
    <message>
        <source>&amp;Dashboard</source>
        <translation>&amp;Dashboard</translation>
    </message>
    <message>
        <source>&amp;Lock the screen</source>
        <translation>&amp;Lock the screen</translation>
    </message>
    <message>
        <source>&amp;Sign out</source>
        <translation>&amp;Sign out</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <source>&amp;Patients</source>
        <translation>&amp;Patients</translation>
    </message>
    <message>
        <source>Patient &amp;list</source>
        <translation>Patient &amp;list</translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation>&amp;New patient…</translation>
    </message>
    <message>
        <source>&amp;Overview</source>
        <translation>&amp;Overview</translation>
    </message>
    <message>
        <source>P&amp;rogram</source>
        <translation>P&amp;rogram</translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation>Pro&amp;gress</translation>
    </message>
    <message>
        <source>&amp;Questionnaires and scales</source>
        <translation>&amp;Questionnaires and scales</translation>
    </message>
    <message>
        <source>&amp;Administration</source>
        <translation>&amp;Administration</translation>
    </message>
    <message>
        <source>&amp;Accounts, audit log and database</source>
        <translation>&amp;Accounts, audit log and database</translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation>&amp;Settings</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>&amp;Language</translation>
    </message>
    <message>
        <source>The system&apos;s language</source>
        <translation>The system&apos;s language</translation>
    </message>
    <message>
        <source>&amp;Idle time before locking…</source>
        <translation>&amp;Idle time before locking…</translation>
    </message>
    <message>
        <source>Screen lock</source>
        <translation>Screen lock</translation>
    </message>
    <message>
        <source>Lock the screen after this many idle minutes (0: never):</source>
        <translation>Lock the screen after this many idle minutes (0: never):</translation>
    </message>
    <message>
        <source>&amp;Calibration</source>
        <translation>&amp;Calibration</translation>
    </message>
    <message>
        <source>Restored from %1. The replaced database is kept as %2.</source>
        <translation>Restored from %1. The replaced database is kept as %2.</translation>
    </message>
    <message>
        <source>(nothing to keep)</source>
        <translation>(nothing to keep)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientForm</name>
    <message>
        <source>Edit patient</source>
        <translation>Edit patient</translation>
    </message>
    <message>
        <source>New patient</source>
        <translation>New patient</translation>
    </message>
    <message>
        <source>optional; identifying, shown only when asked for</source>
        <translation>optional; identifying, shown only when asked for</translation>
    </message>
    <message>
        <source>optional, e.g. 1956</source>
        <translation>optional, e.g. 1956</translation>
    </message>
    <message>
        <source>optional, metres, e.g. 1.72</source>
        <translation>optional, metres, e.g. 1.72</translation>
    </message>
    <message>
        <source>&amp;Pseudonym:</source>
        <translation>&amp;Pseudonym:</translation>
    </message>
    <message>
        <source>Full &amp;name:</source>
        <translation>Full &amp;name:</translation>
    </message>
    <message>
        <source>&amp;Year of birth:</source>
        <translation>&amp;Year of birth:</translation>
    </message>
    <message>
        <source>Se&amp;x:</source>
        <translation>Se&amp;x:</translation>
    </message>
    <message>
        <source>&amp;Handedness:</source>
        <translation>&amp;Handedness:</translation>
    </message>
    <message>
        <source>&amp;Affected side:</source>
        <translation>&amp;Affected side:</translation>
    </message>
    <message>
        <source>H&amp;eight (m):</source>
        <translation>H&amp;eight (m):</translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation>N&amp;otes:</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Save</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>Cancel</translation>
    </message>
    <message>
        <source>Enter a pseudonym.</source>
        <translation>Enter a pseudonym.</translation>
    </message>
    <message>
        <source>Enter a year between %1 and %2.</source>
        <translation>Enter a year between %1 and %2.</translation>
    </message>
    <message>
        <source>Another patient already has this pseudonym.</source>
        <translation>Another patient already has this pseudonym.</translation>
    </message>
    <message>
        <source>A pseudonym has at most %1 characters (an accented letter counts as two).</source>
        <translation>A pseudonym has at most %1 characters (an accented letter counts as two).</translation>
    </message>
    <message>
        <source>Enter the standing height in metres, more than %1 and less than %2.</source>
        <translation>Enter the standing height in metres, more than %1 and less than %2.</translation>
    </message>
    <message>
        <source>Default body of the height</source>
        <translation>Default body of the height</translation>
    </message>
    <message>
        <source>Measured with a tape</source>
        <translation>Measured with a tape</translation>
    </message>
    <message>
        <source>Read from a calibration recording</source>
        <translation>Read from a calibration recording</translation>
    </message>
    <message>
        <source>metres, shoulder joint to shoulder joint</source>
        <translation>metres, shoulder joint to shoulder joint</translation>
    </message>
    <message>
        <source>metres, shoulder joint to elbow</source>
        <translation>metres, shoulder joint to elbow</translation>
    </message>
    <message>
        <source>metres, elbow to wrist</source>
        <translation>metres, elbow to wrist</translation>
    </message>
    <message>
        <source>&amp;Read a recording…</source>
        <translation>&amp;Read a recording…</translation>
    </message>
    <message>
        <source>&amp;Body:</source>
        <translation>&amp;Body:</translation>
    </message>
    <message>
        <source>Calibration recording:</source>
        <translation>Calibration recording:</translation>
    </message>
    <message>
        <source>Shoulder &amp;width (m):</source>
        <translation>Shoulder &amp;width (m):</translation>
    </message>
    <message>
        <source>&amp;Upper arm (m):</source>
        <translation>&amp;Upper arm (m):</translation>
    </message>
    <message>
        <source>&amp;Forearm (m):</source>
        <translation>&amp;Forearm (m):</translation>
    </message>
    <message>
        <source>Calibration recording</source>
        <translation>Calibration recording</translation>
    </message>
    <message>
        <source>BVH recordings (*.bvh)</source>
        <translation>BVH recordings (*.bvh)</translation>
    </message>
    <message>
        <source>No recording read yet.</source>
        <translation>No recording read yet.</translation>
    </message>
    <message>
        <source>This recording cannot give the body: %1</source>
        <translation>This recording cannot give the body: %1</translation>
    </message>
    <message>
        <source>Read the patient&apos;s calibration recording, or choose another body.</source>
        <translation>Read the patient&apos;s calibration recording, or choose another body.</translation>
    </message>
    <message>
        <source>A measured body needs the standing height.</source>
        <translation>A measured body needs the standing height.</translation>
    </message>
    <message>
        <source>Enter the length in metres, more than %1 and less than %2.</source>
        <translation>Enter the length in metres, more than %1 and less than %2.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListModel</name>
    <message>
        <source>never</source>
        <translation>never</translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation>Pseudonym</translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation>Affected side</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sessions</translation>
    </message>
    <message>
        <source>Last session</source>
        <translation>Last session</translation>
    </message>
    <message>
        <source>%1 (archived)</source>
        <translation>%1 (archived)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListPage</name>
    <message>
        <source>&amp;Search:</source>
        <translation>&amp;Search:</translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation>Pseudonym</translation>
    </message>
    <message>
        <source>Search patients by pseudonym</source>
        <translation>Search patients by pseudonym</translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation>&amp;New patient…</translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation>&amp;Open</translation>
    </message>
    <message>
        <source>Patients</source>
        <translation>Patients</translation>
    </message>
    <message>
        <source>Which patients to list</source>
        <translation>Which patients to list</translation>
    </message>
    <message>
        <source>Patients in care</source>
        <translation>Patients in care</translation>
    </message>
    <message>
        <source>Archived patients</source>
        <translation>Archived patients</translation>
    </message>
    <message>
        <source>All patients</source>
        <translation>All patients</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientPage</name>
    <message>
        <source>&amp;Edit…</source>
        <translation>&amp;Edit…</translation>
    </message>
    <message>
        <source>P&amp;rogram…</source>
        <translation>P&amp;rogram…</translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation>Pro&amp;gress</translation>
    </message>
    <message>
        <source>Active program</source>
        <translation>Active program</translation>
    </message>
    <message>
        <source>Detection threshold (JND)</source>
        <translation>Detection threshold (JND)</translation>
    </message>
    <message>
        <source>Next session&apos;s gain</source>
        <translation>Next session&apos;s gain</translation>
    </message>
    <message>
        <source>Last sessions</source>
        <translation>Last sessions</translation>
    </message>
    <message>
        <source>born %1</source>
        <translation>born %1</translation>
    </message>
    <message>
        <source>affected side: %1</source>
        <translation>affected side: %1</translation>
    </message>
    <message>
        <source>height %1 m</source>
        <translation>height %1 m</translation>
    </message>
    <message>
        <source>%1
Games: %2
%3 sessions a week, %4 trials each
Policy: %5
Safety limits: %6 to %7</source>
        <translation>%1
Games: %2
%3 sessions a week, %4 trials each
Policy: %5
Safety limits: %6 to %7</translation>
    </message>
    <message>
        <source>No program prescribed.</source>
        <translation>No program prescribed.</translation>
    </message>
    <message>
        <source>below %1 (noticed at every level presented)</source>
        <translation>below %1 (noticed at every level presented)</translation>
    </message>
    <message>
        <source>above %1 (unnoticed at every level presented)</source>
        <translation>above %1 (unnoticed at every level presented)</translation>
    </message>
    <message>
        <source>Amplification: %1
Hindrance: not measured
Calibrated %2</source>
        <translation>Amplification: %1
Hindrance: not measured
Calibrated %2</translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation>Not calibrated yet.</translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation>Unknown</translation>
    </message>
    <message>
        <source>No gain can be chosen yet</source>
        <translation>No gain can be chosen yet</translation>
    </message>
    <message>
        <source>Started</source>
        <translation>Started</translation>
    </message>
    <message>
        <source>Game</source>
        <translation>Game</translation>
    </message>
    <message>
        <source>Status</source>
        <translation>Status</translation>
    </message>
    <message>
        <source>Trials</source>
        <translation>Trials</translation>
    </message>
    <message>
        <source>Success</source>
        <translation>Success</translation>
    </message>
    <message>
        <source>Mean gain</source>
        <translation>Mean gain</translation>
    </message>
    <message>
        <source>80 % of the amplification JND (%1) gives %2.</source>
        <translation>80 % of the amplification JND (%1) gives %2.</translation>
    </message>
    <message>
        <source>Performance-based: the first session starts at %1.</source>
        <translation>Performance-based: the first session starts at %1.</translation>
    </message>
    <message>
        <source>Performance-based: after %1 successes in %2 trials at %3, the policy proposes %4.</source>
        <translation>Performance-based: after %1 successes in %2 trials at %3, the policy proposes %4.</translation>
    </message>
    <message>
        <source>The program&apos;s fixed gain: %1.</source>
        <translation>The program&apos;s fixed gain: %1.</translation>
    </message>
    <message>
        <source>The safety limits (%1 to %2, at most %3 of change from the last session) bring it to %4.</source>
        <translation>The safety limits (%1 to %2, at most %3 of change from the last session) bring it to %4.</translation>
    </message>
    <message>
        <source>&amp;Calibration…</source>
        <translation>&amp;Calibration…</translation>
    </message>
    <message>
        <source>Session</source>
        <translation>Session</translation>
    </message>
    <message>
        <source>Game of the session</source>
        <translation>Game of the session</translation>
    </message>
    <message>
        <source>Where the session is played</source>
        <translation>Where the session is played</translation>
    </message>
    <message>
        <source>&amp;Start the session</source>
        <translation>&amp;Start the session</translation>
    </message>
    <message>
        <source>Archive %1? The record is kept and exported, but the patient leaves the list and gets no new program or session until restored.</source>
        <translation>Archive %1? The record is kept and exported, but the patient leaves the list and gets no new program or session until restored.</translation>
    </message>
    <message>
        <source>Restore %1 to the patients in care?</source>
        <translation>Restore %1 to the patients in care?</translation>
    </message>
    <message>
        <source>Archive the patient</source>
        <translation>Archive the patient</translation>
    </message>
    <message>
        <source>Restore the patient</source>
        <translation>Restore the patient</translation>
    </message>
    <message>
        <source>Res&amp;tore</source>
        <translation>Res&amp;tore</translation>
    </message>
    <message>
        <source>&amp;Archive…</source>
        <translation>&amp;Archive…</translation>
    </message>
    <message>
        <source>Archived on %1: no new program or session until restored.</source>
        <translation>Archived on %1: no new program or session until restored.</translation>
    </message>
    <message>
        <source>measured with a tape</source>
        <translation>measured with a tape</translation>
    </message>
    <message>
        <source>read from the calibration recording %1</source>
        <translation>read from the calibration recording %1</translation>
    </message>
    <message>
        <source>Body in the games: %1 (height %2 m, shoulder width %3 m, upper arm %4 m, forearm %5 m).</source>
        <translation>Body in the games: %1 (height %2 m, shoulder width %3 m, upper arm %4 m, forearm %5 m).</translation>
    </message>
    <message>
        <source>Body in the games: the default body of a %1 m height (not measured).</source>
        <translation>Body in the games: the default body of a %1 m height (not measured).</translation>
    </message>
    <message>
        <source>Body in the games: the default body of a %1 m height (neither height nor body measured).</source>
        <translation>Body in the games: the default body of a %1 m height (neither height nor body measured).</translation>
    </message>
    <message>
        <source>Distortion: %1</source>
        <translation>Distortion: %1</translation>
    </message>
    <message>
        <source>Distortion: %1, strength %2, action range %3 m</source>
        <translation>Distortion: %1, strength %2, action range %3 m</translation>
    </message>
    <message>
        <source>&amp;Questionnaires and scales…</source>
        <translation>&amp;Questionnaires and scales…</translation>
    </message>
    <message>
        <source>E&amp;xport…</source>
        <translation>E&amp;xport…</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgramPage</name>
    <message>
        <source>&amp;Name:</source>
        <translation>&amp;Name:</translation>
    </message>
    <message>
        <source>&amp;Games:</source>
        <translation>&amp;Games:</translation>
    </message>
    <message>
        <source>Sessions a &amp;week:</source>
        <translation>Sessions a &amp;week:</translation>
    </message>
    <message>
        <source>&amp;Trials a session:</source>
        <translation>&amp;Trials a session:</translation>
    </message>
    <message>
        <source>Gain &amp;policy:</source>
        <translation>Gain &amp;policy:</translation>
    </message>
    <message>
        <source>Ga&amp;in (fixed, or the first session):</source>
        <translation>Ga&amp;in (fixed, or the first session):</translation>
    </message>
    <message>
        <source>&amp;Lowest gain (hindrance limit):</source>
        <translation>&amp;Lowest gain (hindrance limit):</translation>
    </message>
    <message>
        <source>&amp;Highest gain (amplification limit):</source>
        <translation>&amp;Highest gain (amplification limit):</translation>
    </message>
    <message>
        <source>&amp;Save the program</source>
        <translation>&amp;Save the program</translation>
    </message>
    <message>
        <source>Program of %1</source>
        <translation>Program of %1</translation>
    </message>
    <message>
        <source>Reaching program</source>
        <translation>Reaching program</translation>
    </message>
    <message>
        <source>Saved: this is now the patient&apos;s active program.</source>
        <translation>Saved: this is now the patient&apos;s active program.</translation>
    </message>
    <message>
        <source>&amp;Distortion:</source>
        <translation>&amp;Distortion:</translation>
    </message>
    <message>
        <source>&amp;Strength (exponential: no unit; cosine: m):</source>
        <translation>&amp;Strength (exponential: no unit; cosine: m):</translation>
    </message>
    <message>
        <source>&amp;Action range:</source>
        <translation>&amp;Action range:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgressPage</name>
    <message>
        <source>Gain and detection threshold</source>
        <translation>Gain and detection threshold</translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation>Success rate</translation>
    </message>
    <message>
        <source>Movement time</source>
        <translation>Movement time</translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation>Peak speed</translation>
    </message>
    <message>
        <source>Smoothness (SPARC)</source>
        <translation>Smoothness (SPARC)</translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation>Path length ratio</translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation>Progress of %1</translation>
    </message>
    <message>
        <source>Gain (dB)</source>
        <translation>Gain (dB)</translation>
    </message>
    <message>
        <source>JND (dB)</source>
        <translation>JND (dB)</translation>
    </message>
    <message>
        <source>Success (%)</source>
        <translation>Success (%)</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Movement time (s)</translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation>Peak speed (m/s)</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation>Sessions</translation>
    </message>
    <message>
        <source>Questionnaires and scales</source>
        <translation>Questionnaires and scales</translation>
    </message>
    <message>
        <source>credited</source>
        <translation>credited</translation>
    </message>
    <message>
        <source>No questionnaire or clinical scale is recorded yet.</source>
        <translation>No questionnaire or clinical scale is recorded yet.</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::QuestionnairesPage</name>
    <message>
        <source>Instrument</source>
        <translation>Instrument</translation>
    </message>
    <message>
        <source>&amp;Enter…</source>
        <translation>&amp;Enter…</translation>
    </message>
    <message>
        <source>&amp;Instrument:</source>
        <translation>&amp;Instrument:</translation>
    </message>
    <message>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <source>Side</source>
        <translation>Side</translation>
    </message>
    <message>
        <source>Scores</source>
        <translation>Scores</translation>
    </message>
    <message>
        <source>Recorded questionnaires and scales</source>
        <translation>Recorded questionnaires and scales</translation>
    </message>
    <message>
        <source>&amp;Date:</source>
        <translation>&amp;Date:</translation>
    </message>
    <message>
        <source>Side tested</source>
        <translation>Side tested</translation>
    </message>
    <message>
        <source>Assessor:</source>
        <translation>Assessor:</translation>
    </message>
    <message>
        <source>&amp;Cancel</source>
        <translation>&amp;Cancel</translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation>&amp;Save</translation>
    </message>
    <message>
        <source>Questionnaires and scales of %1</source>
        <translation>Questionnaires and scales of %1</translation>
    </message>
    <message>
        <source>Side &amp;tested:</source>
        <translation>Side &amp;tested:</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ScoreNames</name>
    <message>
        <source>Total</source>
        <translation>Total</translation>
    </message>
    <message>
        <source>Ownership</source>
        <translation>Ownership</translation>
    </message>
    <message>
        <source>Agency</source>
        <translation>Agency</translation>
    </message>
    <message>
        <source>Change</source>
        <translation>Change</translation>
    </message>
    <message>
        <source>Appearance</source>
        <translation>Appearance</translation>
    </message>
    <message>
        <source>Response</source>
        <translation>Response</translation>
    </message>
    <message>
        <source>Multi-sensory</source>
        <translation>Multi-sensory</translation>
    </message>
    <message>
        <source>Embodiment</source>
        <translation>Embodiment</translation>
    </message>
    <message>
        <source>Interest/enjoyment</source>
        <translation>Interest/enjoyment</translation>
    </message>
    <message>
        <source>Perceived competence</source>
        <translation>Perceived competence</translation>
    </message>
    <message>
        <source>Effort/importance</source>
        <translation>Effort/importance</translation>
    </message>
    <message>
        <source>Pressure/tension</source>
        <translation>Pressure/tension</translation>
    </message>
    <message>
        <source>A. Shoulder, elbow, forearm</source>
        <translation>A. Shoulder, elbow, forearm</translation>
    </message>
    <message>
        <source>B. Wrist</source>
        <translation>B. Wrist</translation>
    </message>
    <message>
        <source>C. Hand</source>
        <translation>C. Hand</translation>
    </message>
    <message>
        <source>D. Coordination, speed</source>
        <translation>D. Coordination, speed</translation>
    </message>
    <message>
        <source>Grasp</source>
        <translation>Grasp</translation>
    </message>
    <message>
        <source>Grip</source>
        <translation>Grip</translation>
    </message>
    <message>
        <source>Pinch</source>
        <translation>Pinch</translation>
    </message>
    <message>
        <source>Gross movement</source>
        <translation>Gross movement</translation>
    </message>
    <message>
        <source>Left hand</source>
        <translation>Left hand</translation>
    </message>
    <message>
        <source>Right hand</source>
        <translation>Right hand</translation>
    </message>
    <message>
        <source>Detected</source>
        <translation>Detected</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::SessionMonitor</name>
    <message>
        <source>Headset (the system&apos;s OpenXR runtime)</source>
        <translation>Headset (the system&apos;s OpenXR runtime)</translation>
    </message>
    <message>
        <source>Desktop window</source>
        <translation>Desktop window</translation>
    </message>
    <message>
        <source>Simulated patient (demonstration)</source>
        <translation>Simulated patient (demonstration)</translation>
    </message>
    <message>
        <source>No session running.</source>
        <translation>No session running.</translation>
    </message>
    <message>
        <source>S&amp;top the session</source>
        <translation>S&amp;top the session</translation>
    </message>
    <message>
        <source>Trials of the running session</source>
        <translation>Trials of the running session</translation>
    </message>
    <message>
        <source>The session could not be planned: %1</source>
        <translation>The session could not be planned: %1</translation>
    </message>
    <message>
        <source>Session %1: %2</source>
        <translation>Session %1: %2</translation>
    </message>
    <message>
        <source>Gain in force: %1 (%2)</source>
        <translation>Gain in force: %1 (%2)</translation>
    </message>
    <message>
        <source>set by the procedure, trial by trial</source>
        <translation>set by the procedure, trial by trial</translation>
    </message>
    <message>
        <source>Starting the game…</source>
        <translation>Starting the game…</translation>
    </message>
    <message>
        <source>Stopping: the trial under way is dropped, the committed ones kept…</source>
        <translation>Stopping: the trial under way is dropped, the committed ones kept…</translation>
    </message>
    <message>
        <source>Running.</source>
        <translation>Running.</translation>
    </message>
    <message>
        <source>Current target: %1, trial %2</source>
        <translation>Current target: %1, trial %2</translation>
    </message>
    <message>
        <source>Gain in force: %1</source>
        <translation>Gain in force: %1</translation>
    </message>
    <message>
        <source>Trials done: %1 of %2; success: %3</source>
        <translation>Trials done: %1 of %2; success: %3</translation>
    </message>
    <message>
        <source>none yet</source>
        <translation>none yet</translation>
    </message>
    <message>
        <source>Session %1.</source>
        <translation>Session %1.</translation>
    </message>
    <message>
        <source>Session %1. %2</source>
        <translation>Session %1. %2</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::SessionPage</name>
    <message>
        <source>Trials of the session</source>
        <translation>Trials of the session</translation>
    </message>
    <message>
        <source>Hand paths of the selected trial</source>
        <translation>Hand paths of the selected trial</translation>
    </message>
    <message>
        <source>Session of %1 — %2, %3</source>
        <translation>Session of %1 — %2, %3</translation>
    </message>
    <message>
        <source>No trial selected</source>
        <translation>No trial selected</translation>
    </message>
    <message>
        <source>Hand paths of trial %1 (side view)</source>
        <translation>Hand paths of trial %1 (side view)</translation>
    </message>
    <message>
        <source>Real hand</source>
        <translation>Real hand</translation>
    </message>
    <message>
        <source>Displayed hand</source>
        <translation>Displayed hand</translation>
    </message>
    <message>
        <source>Horizontal distance from the start (m)</source>
        <translation>Horizontal distance from the start (m)</translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation>Height (m)</translation>
    </message>
</context>
<context>
    <name>egoreach::ui::TrialTableModel</name>
    <message>
        <source>reached</source>
        <translation>reached</translation>
    </message>
    <message>
        <source>missed</source>
        <translation>missed</translation>
    </message>
    <message>
        <source>noticed</source>
        <translation>noticed</translation>
    </message>
    <message>
        <source>unnoticed</source>
        <translation>unnoticed</translation>
    </message>
    <message>
        <source>Trial</source>
        <translation>Trial</translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation>Outcome</translation>
    </message>
    <message>
        <source>Gain</source>
        <translation>Gain</translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation>Movement time (s)</translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation>Peak speed (m/s)</translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation>Path length ratio</translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation>SPARC</translation>
    </message>
    <message>
        <source>Distortion</source>
        <translation>Distortion</translation>
    </message>
</context>
</TS>
