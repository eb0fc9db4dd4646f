<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>egoreach::ui</name>
    <message>
        <source>%1 dB (×%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>both</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>left-handed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>right-handed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ambidextrous</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>female</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>male</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>other</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>80 % of the JND (unnoticed help)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>performance-based</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fixed gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>administrator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>therapist</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>patient kiosk</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>running</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>completed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>stopped</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>interrupted</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Give the program a name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose at least one game.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Between 1 and 21 sessions a week.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Between 1 and 1000 trials a session.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a gain policy.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Between -20 and +20 dB.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The lowest gain is a hindrance limit: 0 dB or below.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The highest gain is an amplification limit: 0 dB or above.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The gain must lie within the safety limits (%1 to %2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This policy needs the patient&apos;s JND: calibrate the patient first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The gain %1 is above the patient&apos;s JND (%2): the patient will probably notice the distortion.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The highest gain allowed (%1) is above the patient&apos;s JND (%2).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The safety limits cut the policy&apos;s gain: it proposes %1, the limits allow at most %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The safety limits leave a single gain: a performance-based policy cannot adapt it.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AdminPage</name>
    <message>
        <source>Administration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Accounts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audit &amp;log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Accounts</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Unlock the selected account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User &amp;name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Full name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Role:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Kiosk&apos;s &amp;patient:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Create the account</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 is unlocked.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter by user</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Filter by patient number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only between these &amp;dates</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>To (inclusive)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Patient number:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>From / to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Audit log</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Back up…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Restore…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Check the database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database location (used at the next start)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SQLite file on this computer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PostgreSQL server (several workstations)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Kind:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SQLite &amp;file:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PostgreSQL &amp;connection:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save the location</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Back up the database to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SQLite (*.sqlite)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Backed up to %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore the database from</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restore</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database&apos;s content will be replaced by the backup %1. Everyone must sign in again. Continue?</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restored from %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Full name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Role</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>State</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>inactive</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>locked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>active</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>(none: staff account)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Database: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the person&apos;s name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Choose a role.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A kiosk account belongs to one patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Only a kiosk account belongs to a patient.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This user name is already taken.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Account %1 created.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved: the dashboard opens this database at its next start.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Backing up the database…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Restoring the database…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Checking the database…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database is intact (schema version %1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The database has problems:</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::AuditLogModel</name>
    <message>
        <source>When</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Who</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Action</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Row</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Details</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::FirstRunDialog</name>
    <message>
        <source>Welcome to EgoReach</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>There is no clinical database yet. It will be created at:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A new clinic with its first administrator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Repeat the password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Create the clinic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Or try the product first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The demonstration clinic has patients with simulated sessions.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open the &amp;demonstration clinic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Demonstration clinic</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sign in with one of these accounts:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a user name.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The password needs at least %1 characters.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The two passwords differ.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Building the demonstration clinic…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::GameProcess</name>
    <message>
        <source>The game could not be started (%1).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The game stopped unexpectedly (crashed or was killed).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The game ended with an error (exit status %1): %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no message</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::KioskPage</name>
    <message>
        <source>Hello! Today&apos;s exercises</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing is prescribed for today. Please ask your therapist.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Start: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Well done, the session is over.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The session is running…</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LockPage</name>
    <message>
        <source>The screen is locked</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Unlock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>S&amp;witch user</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signed in: %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::LoginDialog</name>
    <message>
        <source>This account is locked after too many wrong passwords. Try again later or ask an administrator to unlock it.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Wrong user name or password.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>EgoReach — sign in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sign in with your EgoReach account.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>User name</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Password</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;User name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Password:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Sign in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::MainWindow</name>
    <message>
        <source>EgoReach dashboard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Signed in as %1 (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Dashboard</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Lock the screen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Sign out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Patients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patient &amp;list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Overview</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P&amp;rogram</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Questionnaires and scales</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Administration</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Accounts, audit log and database</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Settings</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The system&apos;s language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Idle time before locking…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Screen lock</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lock the screen after this many idle minutes (0: never):</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientForm</name>
    <message>
        <source>Edit patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>New patient</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optional; identifying, shown only when asked for</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optional, e.g. 1956</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>optional, metres, e.g. 1.72</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Pseudonym:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Full &amp;name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Year of birth:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Se&amp;x:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Handedness:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Affected side:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>H&amp;eight (m):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>N&amp;otes:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a pseudonym.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter a year between %1 and %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another patient already has this pseudonym.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>A pseudonym has at most %1 characters (an accented letter counts as two).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Enter the standing height in metres, more than %1 and less than %2.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListModel</name>
    <message>
        <source>never</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Affected side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last session</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientListPage</name>
    <message>
        <source>&amp;Search:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pseudonym</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Search patients by pseudonym</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;New patient…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Patients</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::PatientPage</name>
    <message>
        <source>&amp;Edit…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>P&amp;rogram…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pro&amp;gress</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Active program</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Detection threshold (JND)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next session&apos;s gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last sessions</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>born %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>affected side: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>height %1 m</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1
Games: %2
%3 sessions a week, %4 trials each
Policy: %5
Safety limits: %6 to %7</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No program prescribed.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>below %1 (noticed at every level presented)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>above %1 (unnoticed at every level presented)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Amplification: %1
Hindrance: not measured
Calibrated %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not calibrated yet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No gain can be chosen yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Started</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Game</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Status</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trials</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Success</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Mean gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>80 % of the amplification JND (%1) gives %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Performance-based: the first session starts at %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Performance-based: after %1 successes in %2 trials at %3, the policy proposes %4.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The program&apos;s fixed gain: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The safety limits (%1 to %2, at most %3 of change from the last session) bring it to %4.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgramPage</name>
    <message>
        <source>&amp;Name:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Games:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Sessions a &amp;week:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Trials a session:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gain &amp;policy:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Ga&amp;in (fixed, or the first session):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Lowest gain (hindrance limit):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Highest gain (amplification limit):</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save the program</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Program of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Reaching program</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Saved: this is now the patient&apos;s active program.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::ProgressPage</name>
    <message>
        <source>Gain and detection threshold</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Success rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Movement time</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak speed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Smoothness (SPARC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Progress of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gain (dB)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JND (dB)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Success (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::QuestionnairesPage</name>
    <message>
        <source>Questionnaires, clinical scales and the PDF report are not part of this version. Answers recorded with egoreach-cli are kept and will appear here.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::SessionPage</name>
    <message>
        <source>Trials of the session</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand paths of the selected trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Session of %1 — %2, %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No trial selected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Hand paths of trial %1 (side view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Real hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Displayed hand</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Horizontal distance from the start (m)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Height (m)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>egoreach::ui::TrialTableModel</name>
    <message>
        <source>reached</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>missed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>noticed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>unnoticed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Trial</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Outcome</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gain</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Movement time (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Peak speed (m/s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Path length ratio</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>SPARC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Distortion</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
